#include "components/vehicle/checkpoint.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace taut::components {
namespace {

constexpr std::string_view kHeader = "taut-vehicle checkpoint 1";
constexpr std::uintmax_t kMaxBytes = 64 * 1024;

// Every field, in file order: its key and where it lives. An optional is written "none".
struct Field {
  const char* key;
  std::function<std::optional<double>(const VehicleCheckpoint&)> get;
  std::function<void(VehicleCheckpoint&, std::optional<double>)> set;
  bool optional = false;
};

template <class M>
Field plain(const char* key, M member) {
  return {key, [member](const VehicleCheckpoint& c) { return std::optional<double>(member(c)); },
          [member](VehicleCheckpoint& c, std::optional<double> v) { member(c) = *v; }};
}

const std::vector<Field>& fields() {
  using C = VehicleCheckpoint;
  static const std::vector<Field> f = {
      plain(
          "sim_s", [](auto& c) -> auto& { return c.sim_s; }),
      plain(
          "x_m", [](auto& c) -> auto& { return c.truth.x_m; }),
      plain(
          "y_m", [](auto& c) -> auto& { return c.truth.y_m; }),
      plain(
          "psi_rad", [](auto& c) -> auto& { return c.truth.psi_rad; }),
      plain(
          "u_mps", [](auto& c) -> auto& { return c.truth.u_mps; }),
      plain(
          "v_mps", [](auto& c) -> auto& { return c.truth.v_mps; }),
      plain(
          "r_radps", [](auto& c) -> auto& { return c.truth.r_radps; }),
      plain(
          "thrust_n", [](auto& c) -> auto& { return c.truth.thrust_n; }),
      plain(
          "rudder_rad", [](auto& c) -> auto& { return c.truth.rudder_rad; }),
      plain(
          "drift_x_m", [](auto& c) -> auto& { return c.drift_x_m; }),
      plain(
          "drift_y_m", [](auto& c) -> auto& { return c.drift_y_m; }),
      plain(
          "goal_stamp_s", [](auto& c) -> auto& { return c.goal_stamp_s; }),
      {"has_goal", [](const C& c) { return std::optional<double>(c.judge.has_goal ? 1 : 0); },
       [](C& c, std::optional<double> v) { c.judge.has_goal = *v != 0; }},
      {"goal_x_m", [](const C& c) { return std::optional<double>(c.judge.goal.x()); },
       [](C& c, std::optional<double> v) { c.judge.goal.x(*v); }},
      {"goal_y_m", [](const C& c) { return std::optional<double>(c.judge.goal.y()); },
       [](C& c, std::optional<double> v) { c.judge.goal.y(*v); }},
      plain(
          "goal_tolerance_m", [](auto& c) -> auto& { return c.judge.tolerance_m; }),
      {"reached_s", [](const C& c) { return c.judge.reached_s; },
       [](C& c, std::optional<double> v) { c.judge.reached_s = v; }, true},
      {"collided_s", [](const C& c) { return c.judge.collided_s; },
       [](C& c, std::optional<double> v) { c.judge.collided_s = v; }, true},
      {"min_clearance_m", [](const C& c) { return c.judge.min_clearance_m; },
       [](C& c, std::optional<double> v) { c.judge.min_clearance_m = v; }, true},
  };
  return f;
}

}  // namespace

std::string checkpoint_text(const VehicleCheckpoint& c) {
  std::string out(kHeader);
  out += '\n';
  char b[64];
  for (const auto& f : fields()) {
    const auto v = f.get(c);
    if (v) {
      std::snprintf(b, sizeof b, "%.17g", *v);
    } else {
      std::snprintf(b, sizeof b, "none");
    }
    out += std::string(f.key) + " " + b + "\n";
  }
  return out;
}

VehicleCheckpoint parse_checkpoint(std::string_view text, const std::string& path) {
  auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
  };
  std::map<std::string, const Field*> by_key;
  for (const auto& f : fields()) by_key[f.key] = &f;
  std::map<std::string, int> seen;
  VehicleCheckpoint c;
  std::istringstream in{std::string(text)};
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != kHeader)
        fail(1, "not a taut-vehicle checkpoint (expected '" + std::string(kHeader) + "')");
      continue;
    }
    if (line.empty()) continue;
    const auto space = line.find(' ');
    const std::string key = line.substr(0, space);
    const auto it = by_key.find(key);
    if (it == by_key.end()) fail(n, "unknown key '" + key + "'");
    if (seen.count(key))
      fail(n, key + ": given twice (first on line " + std::to_string(seen[key]) + ")");
    seen[key] = n;
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    if (value == "none") {
      if (!it->second->optional) fail(n, key + ": expected a finite number, got 'none'");
      it->second->set(c, std::nullopt);
      continue;
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || ec != std::errc() || end != value.data() + value.size() ||
        !std::isfinite(v)) {
      fail(n, key + ": expected a finite number, got '" + value + "'");
    }
    it->second->set(c, v);
  }
  if (n == 0) fail(1, "empty file");
  for (const auto& f : fields()) {
    if (!seen.count(f.key)) fail(n, std::string("missing key '") + f.key + "'");
  }
  return c;
}

void save_checkpoint(const std::string& path, const VehicleCheckpoint& c) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << checkpoint_text(c);
    out.flush();
    if (!out) throw std::runtime_error(tmp + ": could not write the vehicle checkpoint");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error(path + ": could not replace the vehicle checkpoint: " + ec.message());
}

std::optional<VehicleCheckpoint> load_checkpoint(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) return std::nullopt;
  if (!std::filesystem::is_regular_file(status))
    throw std::runtime_error(path + ": not a regular file");
  if (std::filesystem::file_size(path, ec) > kMaxBytes) {
    throw std::runtime_error(path + ": larger than " + std::to_string(kMaxBytes) +
                             " bytes, not a checkpoint");
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_checkpoint(text.str(), path);
}

}  // namespace taut::components

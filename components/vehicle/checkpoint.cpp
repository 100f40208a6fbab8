#include "components/vehicle/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace taut::components {
namespace {

constexpr std::string_view kHeader = "taut-vehicle checkpoint 1";
constexpr std::uintmax_t kMaxBytes = 64 * 1024;

// Every field, in file order. The last four may be "none" (the judge has not latched them).
constexpr const char* kKeys[] = {
    "sim_s",           "x_m",      "y_m",        "psi_rad",          "u_mps",     "v_mps",
    "r_radps",         "thrust_n", "rudder_rad", "drift_x_m",        "drift_y_m", "goal_stamp_s",
    "has_goal",        "goal_x_m", "goal_y_m",   "goal_tolerance_m", "reached_s", "collided_s",
    "min_clearance_m", "hold_m"};
constexpr std::size_t kFields = std::size(kKeys), kFirstOptional = kFields - 4;
using Values = std::array<std::optional<double>, kFields>;

Values values_of(const VehicleCheckpoint& c) {
  const auto& t = c.truth;
  const auto& j = c.judge;
  return {c.sim_s,
          t.x_m,
          t.y_m,
          t.psi_rad,
          t.u_mps,
          t.v_mps,
          t.r_radps,
          t.thrust_n,
          t.rudder_rad,
          c.drift_x_m,
          c.drift_y_m,
          c.goal_stamp_s,
          j.has_goal ? 1.0 : 0.0,
          j.goal.x(),
          j.goal.y(),
          j.tolerance_m,
          j.reached_s,
          j.collided_s,
          j.min_clearance_m,
          j.hold_m};
}

// Every non-optional value is present (the parser checked).
VehicleCheckpoint checkpoint_of(const Values& v) {
  VehicleCheckpoint c;
  auto& t = c.truth;
  auto& j = c.judge;
  double* plain[] = {&c.sim_s,      &t.x_m,       &t.y_m,       &t.psi_rad,
                     &t.u_mps,      &t.v_mps,     &t.r_radps,   &t.thrust_n,
                     &t.rudder_rad, &c.drift_x_m, &c.drift_y_m, &c.goal_stamp_s};
  for (std::size_t i = 0; i < std::size(plain); ++i) *plain[i] = *v[i];
  j.has_goal = *v[12] != 0;
  j.goal = geometry::Point(*v[13], *v[14]);
  j.tolerance_m = *v[15];
  j.reached_s = v[16];
  j.collided_s = v[17];
  j.min_clearance_m = v[18];
  j.hold_m = v[19];
  return c;
}

}  // namespace

std::string checkpoint_text(const VehicleCheckpoint& c) {
  std::string out(kHeader);
  out += '\n';
  const Values v = values_of(c);
  char b[64];
  for (std::size_t i = 0; i < kFields; ++i) {
    if (v[i]) {
      std::snprintf(b, sizeof b, "%.17g", *v[i]);
    } else {
      std::snprintf(b, sizeof b, "none");
    }
    out += std::string(kKeys[i]) + " " + b + "\n";
  }
  return out;
}

VehicleCheckpoint parse_checkpoint(std::string_view text, const std::string& path) {
  auto fail = [&](int line, const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
  };
  Values values;
  std::array<int, kFields> seen_on{};  // the line of each key; 0: not yet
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
    const auto at = std::find(std::begin(kKeys), std::end(kKeys), key);
    if (at == std::end(kKeys)) fail(n, "unknown key '" + key + "'");
    const auto i = static_cast<std::size_t>(at - std::begin(kKeys));
    if (seen_on[i] != 0)
      fail(n, key + ": given twice (first on line " + std::to_string(seen_on[i]) + ")");
    seen_on[i] = n;
    const std::string value = space == std::string::npos ? "" : line.substr(space + 1);
    if (value == "none") {
      if (i < kFirstOptional) fail(n, key + ": expected a finite number, got 'none'");
      continue;
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (value.empty() || ec != std::errc() || end != value.data() + value.size() ||
        !std::isfinite(v)) {
      fail(n, key + ": expected a finite number, got '" + value + "'");
    }
    values[i] = v;
  }
  if (n == 0) fail(1, "empty file");
  for (std::size_t i = 0; i < kFields; ++i) {
    if (seen_on[i] == 0) fail(n, std::string("missing key '") + kKeys[i] + "'");
  }
  return checkpoint_of(values);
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

// Writes the seed corpus of the fuzz targets (tests/fuzz/corpus): every shipped config,
// system, scenario and mission behind its loader's selector byte, and valid samples of every
// type behind theirs. Run by tools/fuzz --seeds; the output is committed.
//   taut_fuzz_make_seeds SOURCE_DIR OUT_DIR
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/dds/cdr.hpp"
#include "common/dds/msg_codec.hpp"

namespace fs = std::filesystem;

namespace {
void write(const fs::path& p, std::uint8_t selector, const std::string& body) {
  std::ofstream out(p, std::ios::binary);
  out.put(static_cast<char>(selector));
  out << body;
}

template <class T>
void samples(const fs::path& dir, std::uint8_t selector, const char* name) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto bytes = taut::dds::to_cdr(taut::dds::filled_sample<T>(seed));
    write(dir / (std::string(name) + "-" + std::to_string(seed)), selector,
          std::string(bytes.begin(), bytes.end()));
  }
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: taut_fuzz_make_seeds SOURCE_DIR OUT_DIR\n");
    return 2;
  }
  const fs::path src(argv[1]), out(argv[2]);
  fs::create_directories(out / "config");
  fs::create_directories(out / "samples");
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::vector<std::pair<std::string, std::uint8_t>> configs = {
      {"vehicle", 0}, {"sonar", 1}, {"modeller", 2}, {"planner", 3}, {"autopilot", 4}};
  for (const auto& [name, sel] : configs) {
    write(out / "config" / name, sel, slurp(src / "deploy/config" / (name + ".yaml")));
  }
  for (const auto& dir : {"systems", "missions", "scenarios"}) {
    const std::uint8_t sel = std::string(dir) == "systems"    ? 5
                             : dir == std::string("missions") ? 6
                                                              : 7;
    for (const auto& e : fs::directory_iterator(src / "deploy" / dir)) {
      write(out / "config" / (std::string(dir) + "-" + e.path().stem().string()), sel,
            slurp(e.path()));
    }
  }
  samples<taut::msg::VehicleState>(out / "samples", 0, "vehicle_state");
  samples<taut::msg::SonarImage>(out / "samples", 1, "sonar_image");
  samples<taut::msg::ObstacleMap>(out / "samples", 2, "obstacle_map");
  samples<taut::msg::PlannedPath>(out / "samples", 3, "planned_path");
  samples<taut::msg::ActuatorCommand>(out / "samples", 4, "actuator_command");
  samples<taut::msg::MissionGoal>(out / "samples", 5, "mission_goal");
  samples<taut::msg::Health>(out / "samples", 6, "health");
  samples<taut::msg::Contact>(out / "samples", 7, "contact");
  std::printf("seeds written to %s\n", out.c_str());
  return 0;
}

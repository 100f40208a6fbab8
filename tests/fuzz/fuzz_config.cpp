// Fuzz target: every file loader Taut has (component configs, system, scenario, mission) on
// arbitrary text. The first byte picks the loader. A ConfigError is the expected answer to bad
// text; anything else that escapes, and any crash or sanitizer report, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/config/config.hpp"
#include "common/launch/system.hpp"
#include "common/scenario/mission.hpp"
#include "common/scenario/scenario.hpp"
#include "components/autopilot/autopilot_node.hpp"
#include "components/modeller/modeller_node.hpp"
#include "components/planner/planner_node.hpp"
#include "components/sonar/sonar_node.hpp"
#include "components/vehicle/vehicle_node.hpp"

namespace {
template <class P>
void load(const std::string& text) {
  try {
    (void)taut::config::load_string<P>(text, "fuzz.yaml");
  } catch (const taut::config::ConfigError&) {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 8) {
    case 0:
      load<taut::components::VehicleParams>(text);
      break;
    case 1:
      load<taut::components::SonarComponentParams>(text);
      break;
    case 2:
      load<taut::components::ModellerComponentParams>(text);
      break;
    case 3:
      load<taut::components::PlannerComponentParams>(text);
      break;
    case 4:
      load<taut::components::AutopilotComponentParams>(text);
      break;
    case 5:
      load<taut::launch::SystemParams>(text);
      break;
    case 6:
      load<taut::scenario::MissionParams>(text);
      break;
    case 7:
      try {
        (void)taut::scenario::load_scenario_text(text, "fuzz.yaml");
      } catch (const taut::config::ConfigError&) {
      }
      break;
  }
  return 0;
}

// taut-sonar: forward-looking imaging sonar emulator: vehicle state in, sonar images out.
#include "common/runtime/main.hpp"
#include "components/sonar/sonar_component.hpp"

int main(int argc, char** argv) {
  static const taut::runtime::ComponentInfo info{
      "taut-sonar",
      "Forward-looking imaging sonar emulator: vehicle state in, sonar images out.",
      {taut::dds::topics::kVehicleState},
      {taut::dds::topics::kSonarImage}};
  return taut::runtime::component_main<taut::components::SonarComponentParams,
                                       taut::components::SonarComponent>(argc, argv, info);
}

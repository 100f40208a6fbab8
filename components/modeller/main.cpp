// taut-modeller: obstacle modeller: sonar images and vehicle state in, polygons and
// C-obstacles out.
#include "common/runtime/main.hpp"
#include "components/modeller/modeller_component.hpp"

int main(int argc, char** argv) {
  static const taut::runtime::ComponentInfo info{
      "taut-modeller",
      "Obstacle modeller: sonar images and vehicle state in, polygons and C-obstacles out.",
      {taut::dds::topics::kSonarImage, taut::dds::topics::kVehicleState,
       taut::dds::topics::kMissionGoal, taut::dds::topics::kContacts},
      {taut::dds::topics::kObstacleMap}};
  return taut::runtime::component_main<taut::components::ModellerComponentParams,
                                       taut::components::ModellerComponent>(argc, argv, info);
}

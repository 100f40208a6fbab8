// taut-modeller: obstacle modeller: sonar images and vehicle state in, polygons and C-obstacles out.
// The DDS interface is complete; the algorithm is wired in by its own issue.
#include "common/runtime/main.hpp"
#include "components/shell/interface_shell.hpp"

namespace {
const taut::runtime::ComponentInfo& info() {
  static const taut::runtime::ComponentInfo i{
      "taut-modeller",
      "Obstacle modeller: sonar images and vehicle state in, polygons and C-obstacles out.",
      {taut::dds::topics::kSonarImage, taut::dds::topics::kVehicleState, taut::dds::topics::kMissionGoal},
      {taut::dds::topics::kObstacleMap}};
  return i;
}

struct Params : taut::components::ShellParams {
  Params() { rate_hz = 15.0; }
};

class Shell : public taut::components::InterfaceShell {
 public:
  explicit Shell(const Params& p) : InterfaceShell(info(), p) {}
};
}  // namespace

int main(int argc, char** argv) {
  return taut::runtime::component_main<Params, Shell>(argc, argv, info());
}

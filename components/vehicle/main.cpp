// taut-vehicle: REMUS 100 vehicle simulator: actuator commands in, vehicle state out.
// The DDS interface is complete; the algorithm is wired in by its own issue.
#include "common/runtime/main.hpp"
#include "components/shell/interface_shell.hpp"

namespace {
const taut::runtime::ComponentInfo& info() {
  static const taut::runtime::ComponentInfo i{
      "taut-vehicle",
      "REMUS 100 vehicle simulator: actuator commands in, vehicle state out.",
      {taut::dds::topics::kActuatorCommand},
      {taut::dds::topics::kVehicleState}};
  return i;
}

struct Params : taut::components::ShellParams {
  Params() { rate_hz = 20.0; }
};

class Shell : public taut::components::InterfaceShell {
 public:
  explicit Shell(const Params& p) : InterfaceShell(info(), p) {}
};
}  // namespace

int main(int argc, char** argv) {
  return taut::runtime::component_main<Params, Shell>(argc, argv, info());
}

#pragma once
// The DDS side of a component whose algorithm is not wired in yet: it creates a reader for
// every input and a writer for every output of its interface, takes (and so counts and
// validates) whatever arrives, and publishes nothing on its outputs. The real components
// (issues: vehicle and autopilot, sonar and modeller, planner) replace it one by one.

#include <memory>
#include <vector>

#include "common/runtime/component.hpp"

namespace taut::components {

struct ShellParams {
  double rate_hz = 10.0;

  template <class V>
  void describe(V& v) {
    v.number("rate_hz", rate_hz, 0.1, 200.0, "cycle rate in sim time [Hz]");
  }
};

class InterfaceShell : public runtime::Component {
 public:
  InterfaceShell(runtime::ComponentInfo info, ShellParams params);
  ~InterfaceShell() override;
  runtime::Schedule schedule() const override { return {params_.rate_hz, true}; }
  void configure(runtime::Context& ctx) override;
  void cycle(runtime::Context& ctx, double now_s) override;

 private:
  struct Endpoint;
  runtime::ComponentInfo info_;
  ShellParams params_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
};

}  // namespace taut::components

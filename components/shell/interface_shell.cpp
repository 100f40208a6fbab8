#include "components/shell/interface_shell.hpp"

#include <functional>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"

namespace taut::components {

struct InterfaceShell::Endpoint {
  std::shared_ptr<void> holder;            // a dds::Reader<T> or dds::Writer<T>
  std::function<void(double)> drain;       // readers: take and drop
};

InterfaceShell::InterfaceShell(runtime::ComponentInfo info, ShellParams params)
    : info_(std::move(info)), params_(params) {}

InterfaceShell::~InterfaceShell() = default;

void InterfaceShell::configure(runtime::Context& ctx) {
  for (const auto& spec : info_.inputs) {
    dds::dispatch_type(spec.type_name, [&]<class T>(std::type_identity<T>) {
      typename dds::Reader<T>::Options options;
      options.on_event = [&ctx] { ctx.trigger(); };
      auto reader = std::make_shared<dds::Reader<T>>(ctx.participant(), spec, options);
      auto e = std::make_unique<Endpoint>();
      e->drain = [r = reader.get()](double now) {
        std::vector<T> samples;
        r->take(samples, now);
      };
      e->holder = std::move(reader);
      endpoints_.push_back(std::move(e));
    });
  }
  for (const auto& spec : info_.outputs) {
    dds::dispatch_type(spec.type_name, [&]<class T>(std::type_identity<T>) {
      auto e = std::make_unique<Endpoint>();
      e->holder = std::make_shared<dds::Writer<T>>(ctx.participant(), spec);
      endpoints_.push_back(std::move(e));
    });
  }
  ctx.set_mode("NOT_IMPLEMENTED");
}

void InterfaceShell::cycle(runtime::Context& /*ctx*/, double now_s) {
  for (auto& e : endpoints_) {
    if (e->drain) e->drain(now_s);
  }
}

}  // namespace taut::components

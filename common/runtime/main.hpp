#pragma once
// The command line every component binary shares (MOOS-IvP's --example and --interface):
//   --config FILE  --domain N  --validate-config FILE  --print-example-config
//   --print-interface  --help  --warp W  --epoch S  --qos FILE  --participant-profile NAME
//   --run-for S
// A config is loaded and validated before any DDS entity exists; a bad one exits with
// status 2 and every problem on stderr.

#include <functional>
#include <memory>
#include <string>

#include "common/config/config.hpp"
#include "common/runtime/component.hpp"
#include "common/util/args.hpp"

namespace taut::runtime {

struct ComponentFactory {
  std::function<std::string()> example_config;
  // Loads and validates FILE (throws config::ConfigError); empty path: defaults.
  std::function<std::unique_ptr<Component>(const std::string& path)> make;
};

int component_main(int argc, char** argv, const ComponentInfo& info,
                   const ComponentFactory& factory);

// The usual factory for a component class constructed from its Params struct.
template <class Params, class Impl>
int component_main(int argc, char** argv, const ComponentInfo& info) {
  ComponentFactory f;
  f.example_config = [] { return config::example_yaml<Params>(); };
  f.make = [](const std::string& path) -> std::unique_ptr<Component> {
    Params p = path.empty() ? config::load_string<Params>(config::example_yaml<Params>(),
                                                          "<built-in defaults>")
                            : config::load_file<Params>(path);
    return std::make_unique<Impl>(p);
  };
  return component_main(argc, argv, info, f);
}

// Common DDS and clock options (also used by the `taut` tools).
void add_runtime_options(util::Args& args);
ExecutorOptions runtime_options(const util::Args& args);

}  // namespace taut::runtime

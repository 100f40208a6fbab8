#include "common/runtime/main.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "common/runtime/signals.hpp"
#include "common/security/security.hpp"
#include "common/status/memory.hpp"
#include "common/util/args.hpp"

namespace taut::runtime {

namespace {
std::string env_or(const char* name, std::string fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

void print_topic(std::ostream& out, const dds::TopicSpec& t) {
  out << "  - topic: " << t.name << "\n"
      << "    type: " << t.type_name << "\n"
      << "    qos_profile: " << t.qos_profile << "\n"
      << "    nominal_rate_hz: " << t.nominal_rate_hz << "\n";
}
}  // namespace

void add_runtime_options(util::Args& args) {
  args.integer("domain", "N", "DDS domain id (env TAUT_DOMAIN)", env_or("TAUT_DOMAIN", "0"), 0, 232)
      .option("qos", "FILE", "Fast DDS XML profile file (env TAUT_QOS_FILE)",
              env_or("TAUT_QOS_FILE", ""))
      .option("participant-profile", "NAME",
              "participant profile in the XML file (env TAUT_PARTICIPANT_PROFILE)",
              env_or("TAUT_PARTICIPANT_PROFILE", "taut.participant"))
      .option("security", "DIR",
              "DDS Security: join with this process's own identity from DIR, made by `taut "
              "security init` (env TAUT_SECURITY_DIR; empty: no security)",
              env_or("TAUT_SECURITY_DIR", ""))
      .option("names", "taut|ros2",
              "topic and type names on the wire: Taut's (taut/vehicle_state) or ROS 2's "
              "(rt/taut/vehicle_state, taut::msg::dds_::VehicleState_) (env TAUT_NAMES)",
              env_or("TAUT_NAMES", "taut"))
      .number("warp", "W", "time warp: sim time runs W times wall time (env TAUT_WARP)",
              env_or("TAUT_WARP", "1"), 0.01, 1000.0)
      .number("epoch", "S",
              "shared epoch, Unix seconds; sim time = warp x (now - epoch) (env TAUT_EPOCH)",
              env_or("TAUT_EPOCH", "0"), 0.0, 10000000000.0);
}

ExecutorOptions runtime_options(const util::Args& args) {
  ExecutorOptions o;
  o.participant.domain_id = static_cast<int>(args.get_int("domain"));
  o.participant.qos_file = args.get("qos");
  o.participant.profile = args.get("participant-profile");
  o.participant.security_dir = args.get("security");
  o.participant.security_role = "monitor";  // tools read; components and writers say who they are
  const std::string names = args.get("names");
  if (names != "taut" && names != "ros2") {
    throw util::ArgError("--names: expected taut or ros2, got '" + names + "'");
  }
  o.participant.names = names == "ros2" ? dds::WireNames::kRos2 : dds::WireNames::kTaut;
  o.warp = args.get_double("warp");
  o.epoch_unix_s = args.get_double("epoch");
  o.participant.warp = o.warp;
  return o;
}

int component_main(int argc, char** argv, const ComponentInfo& info,
                   const ComponentFactory& factory) {
  StopSignal::install();
  util::Args args;
  args.option("config", "FILE", "YAML config file (default: the built-in example config)")
      .option("validate-config", "FILE", "check FILE and exit: 0 valid, 2 invalid")
      .flag("print-example-config", "print a complete, commented config and exit")
      .flag("print-interface", "print topics in and out, types and QoS profiles, and exit")
      .number("run-for", "S", "stop by itself after S wall seconds (0: run until stopped)", "0",
              0.0, 1000000000.0)
      .flag("no-memory-lock", "do not lock pages in RAM (by default they are, as touched)")
      .flag("help", "show this help and exit");
  add_runtime_options(args);
  try {
    args.parse(argc, argv);
  } catch (const util::ArgError& e) {
    std::fprintf(stderr, "%s: %s\ntry '%s --help'\n", info.name.c_str(), e.what(),
                 info.name.c_str());
    return 2;
  }
  if (args.has("help")) {
    std::cout << "usage: " << info.name << " [options]\n" << info.summary << "\n\n" << args.help();
    return 0;
  }
  if (args.has("print-example-config")) {
    std::cout << "# " << info.name
              << " config: every key is required; units are in the key names.\n"
              << factory.example_config();
    return 0;
  }
  if (args.has("print-interface")) {
    std::cout << "component: " << info.name << "\ninputs:\n";
    for (const auto& t : info.inputs) print_topic(std::cout, t);
    std::cout << "outputs:\n";
    for (const auto& t : info.outputs) print_topic(std::cout, t);
    print_topic(std::cout, dds::topics::kHealth);
    return 0;
  }
  if (args.has("validate-config")) {
    const std::string path = args.get("validate-config");
    try {
      factory.make(path);
    } catch (const config::ConfigError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    } catch (const std::exception& e) {  // e.g. a scenario the config names does not exist
      std::fprintf(stderr, "%s: %s: %s\n", info.name.c_str(), path.c_str(), e.what());
      return 2;
    }
    std::printf("%s: valid %s config\n", path.c_str(), info.name.c_str());
    return 0;
  }

  std::unique_ptr<Component> component;
  ExecutorOptions options;
  try {
    component = factory.make(args.get("config"));
    options = runtime_options(args);
    options.max_run_s = args.get_double("run-for");
    if (const auto* role = security::role_of_binary(info.name)) {
      options.participant.security_role = role->name;
    }
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", info.name.c_str(), e.what());
    return 2;
  }
  if (!args.has("config")) {
    std::fprintf(stderr, "%s: no --config given, running on the built-in defaults\n",
                 info.name.c_str());
  }
  if (!args.has("no-memory-lock")) {
    if (const std::string why = lock_memory(); !why.empty()) {
      std::fprintf(stderr, "%s: warning: memory not locked, page-ins may stall cycles: %s\n",
                   info.name.c_str(), why.c_str());
    }
  }
  try {
    return run_component(info, std::move(component), options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", info.name.c_str(), e.what());
    return 1;
  }
}

}  // namespace taut::runtime

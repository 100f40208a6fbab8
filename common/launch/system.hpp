#pragma once
// System descriptions (deploy/systems/*.yaml): which machines run which components with
// which configs, the DDS domain, the QoS profile file, the time warp and the discovery mode.
// `taut launch FILE --machine NAME` turns one machine's entry into supervised children; the
// same file launched on every machine forms one system. Pure: config + POSIX, no DDS.

#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/launch/supervisor.hpp"

namespace taut::launch {

struct ComponentEntry {
  std::string name = "planner";
  std::string program = "taut-planner";
  std::string config;  // relative to the system file's directory; empty: built-in defaults
  std::string args;    // extra arguments, separated by spaces
  std::string restart = "on-failure";
  int nice = 0;
  int rt_priority = 0;
  template <class V>
  void describe(V& v) {
    v.text("name", name, "name of this process, unique on its machine (prefix of its log lines)");
    v.text("program", program, "executable: a name found next to `taut` or on PATH, or a path");
    v.text("config", config,
           "config file passed as --config (relative: to this file's directory; empty: the "
           "component's built-in defaults)");
    v.text("args", args, "extra arguments, separated by spaces (empty: none)");
    v.choice("restart", restart, {"never", "on-failure", "always"},
             "restart after an exit: never, on-failure (non-zero status or a signal), always");
    v.integer("nice", nice, -20, 19,
              "scheduling niceness (negative: ahead of tools and recorders; needs root or "
              "CAP_SYS_NICE, else the process runs at the launcher's and says so)");
    v.integer("rt_priority", rt_priority, 0, 99,
              "0: normal scheduling; 1-99: SCHED_FIFO at this priority, for every thread of the "
              "process, ahead of every normal process (needs root or CAP_SYS_NICE, else it runs "
              "without and says so)");
  }
};

struct MachineEntry {
  std::string name = "local";
  std::vector<ComponentEntry> components{ComponentEntry{}};
  template <class V>
  void describe(V& v) {
    v.text("name", name, "machine name, chosen with `taut launch --machine NAME`");
    v.list("components", components, 0, "processes this machine runs");
  }
};

// How the participants find each other.
enum class Discovery { kSimple, kServer };

struct DiscoveryParams {
  Discovery mode = Discovery::kSimple;
  std::string server_machine;
  std::string server_address = "127.0.0.1";
  int server_port = 11811;
  template <class V>
  void describe(V& v) {
    v.choice("mode", mode, {{"simple", Discovery::kSimple}, {"server", Discovery::kServer}},
             "simple: every process on one host with the default participant profile; server: "
             "Fast DDS discovery server (fast-discovery-server), for several hosts");
    v.text("server_machine", server_machine,
           "server mode: the machine that runs the discovery server");
    v.text("server_address", server_address, "server mode: IPv4 address the server listens on");
    v.integer("server_port", server_port, 1, 65535, "server mode: UDP port of the server");
  }
};

struct RestartParams {
  double backoff_initial_s = 0.5;
  double backoff_max_s = 8;
  double stable_after_s = 30;
  int max_restarts = 5;
  template <class V>
  void describe(V& v) {
    v.number("backoff_initial_s", backoff_initial_s, 0, 600,
             "delay before the first restart of a process [s, wall]");
    v.number("backoff_max_s", backoff_max_s, 0, 3600,
             "the delay doubles per consecutive restart up to this [s, wall]");
    v.number("stable_after_s", stable_after_s, 0, 86400,
             "a process that ran this long restarts from the initial delay again [s, wall]");
    v.integer("max_restarts", max_restarts, -1, 1000000,
              "restarts per process before giving up (-1: unlimited)");
  }
};

struct SystemParams {
  std::string name = "taut-local";
  int domain = 0;
  std::string qos_file;
  double warp = 1;
  std::string participant_profile = "taut.participant";
  std::string security;
  DiscoveryParams discovery;
  RestartParams restart;
  std::vector<MachineEntry> machines{MachineEntry{}};
  template <class V>
  void describe(V& v) {
    v.text("name", name, "system name");
    v.integer("domain", domain, 0, 232, "DDS domain id of every process");
    v.text("qos_file", qos_file,
           "Fast DDS XML profile file (relative: to this file's directory; empty: the default "
           "deploy/qos/taut_qos.xml)");
    v.number("warp", warp, 0.01, 1000, "time warp: sim time runs this many times wall time");
    v.text("participant_profile", participant_profile,
           "participant profile in the XML file (server mode: a profile for the discovery "
           "server's clients, e.g. taut.participant.lan)");
    v.text("security", security,
           "DDS Security directory made by `taut security init` (relative: to this file's "
           "directory; empty: no security): each process joins with its own identity from it");
    v.section("discovery", discovery, "how the processes find each other");
    v.section("restart", restart, "what happens when a process exits");
    v.list("machines", machines, 1, "the machines and what each runs");
  }
  void validate(config::Checker& c) const;
};

struct System {
  SystemParams params;
  std::string file;       // where it was loaded from
  std::string dir;        // its directory (relative paths are resolved from here)
  config::Source source;  // the line of each key, for later checks' messages
};

// Loads and validates; throws config::ConfigError listing every problem.
System load_system(const std::string& path);
// The QoS file the processes will load: the file's qos_file (beside it), else `fallback`.
std::string qos_file_of(const System& s, const std::string& fallback);

struct LaunchOptions {
  std::string machine;                 // empty: the only machine of the file
  double epoch_unix_s = 0;             // shared epoch of sim time; 0: now
  std::string log_dir;                 // each process's log file goes here (empty: none)
  std::vector<std::string> extra_env;  // KEY=VALUE for every child
  std::string default_qos_file;        // the QoS file when the system names none (for the server)
};

// The children of one machine: components, plus the discovery server on its machine.
// Throws std::runtime_error for an unknown machine name.
std::vector<ChildSpec> machine_children(const System& system, const LaunchOptions& options);
Backoff backoff_of(const SystemParams& p);

}  // namespace taut::launch

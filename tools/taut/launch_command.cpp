// taut launch FILE [--machine NAME]: run one machine's part of a system description.
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "commands.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"
#include "common/launch/capture.hpp"
#include "common/launch/notify.hpp"
#include "common/launch/shm.hpp"
#include "common/launch/supervisor.hpp"
#include "common/launch/system.hpp"
#include "common/runtime/signals.hpp"
#include "common/security/security.hpp"
#include "common/util/data_path.hpp"
#include "common/util/text.hpp"
#include "tool_support.hpp"

namespace taut::cli {

namespace {
// Runs `program --validate-config FILE` for every component with a config; false (with the
// component's own error lines on stderr) if any refuses its file.
bool validate_configs(const std::vector<launch::ChildSpec>& children) {
  bool ok = true;
  for (const auto& c : children) {
    const auto it = std::find(c.argv.begin(), c.argv.end(), "--config");
    if (it == c.argv.end() || it + 1 == c.argv.end()) continue;
    const std::string program = launch::find_program(c.argv[0], {util::exe_dir()});
    if (program.empty()) continue;  // Supervisor::add reports it
    const auto r = launch::run_captured(program, {"--validate-config", *(it + 1)}, true);
    if (r.status != 0) {
      std::fprintf(stderr, "taut launch: %s: config %s refused:\n%s", c.name.c_str(),
                   (it + 1)->c_str(), r.out.c_str());
      ok = false;
    }
  }
  return ok;
}

// Every profile the processes will ask the QoS file for is in it: refused here, before anything
// starts, naming the system file's line and key (a participant profile that is not there would
// otherwise be replaced by the default one without a word).
void check_profiles(const launch::System& system, const std::string& default_qos) {
  const std::string qos = launch::qos_file_of(system, default_qos);
  if (qos.empty()) return;  // no QoS file at all: the processes say so
  std::vector<std::string> problems;
  for (const auto& m : dds::missing_profiles(qos, system.params.participant_profile)) {
    const std::string key = m.participant ? "participant_profile" : "qos_file";
    const int line = system.source.line_of(key);
    problems.push_back(system.file + ":" + std::to_string(line > 0 ? line : 1) + ": " + key + ": " +
                       qos + " has no " + m.what);
  }
  if (!problems.empty()) throw config::ConfigError(std::move(problems));
}

// Readiness for a service manager: every component this launcher started has published a
// Health from the process it started (its pid), past configuration. Reads Health on the
// system's domain with the components' own participant settings.
class Readiness {
 public:
  Readiness(const launch::System& system, const std::vector<launch::ChildSpec>& children) {
    dds::ParticipantOptions o;
    o.domain_id = system.params.domain;
    o.profile = system.params.participant_profile;
    o.warp = system.params.warp;
    o.name = "taut-launch";
    o.security_role = "monitor";
    o.security_dir = dds::default_security_dir();  // the children inherit it, unless the file says
    for (const auto& c : children) {
      if (c.name == "discovery-server") continue;
      expected_[c.name] = std::filesystem::path(c.argv[0]).filename().string();
      for (const auto& e : c.env) {  // the components' discovery and QoS file are ours too
        const auto eq = e.find('=');
        if (e.compare(0, eq, "TAUT_QOS_FILE") == 0) o.qos_file = e.substr(eq + 1);
        if (e.compare(0, eq, "TAUT_SECURITY_DIR") == 0) o.security_dir = e.substr(eq + 1);
        if (e.compare(0, eq, "ROS_DISCOVERY_SERVER") == 0)
          ::setenv("ROS_DISCOVERY_SERVER", e.substr(eq + 1).c_str(), 1);
      }
    }
    participant_ = std::make_unique<dds::Participant>(o);
    // Durable, no deadline or lease: every Health writer matches whatever its warp.
    const auto qos = participant_->reader_qos(dds::TopicSpec{
        dds::topics::kHealth.name, dds::topics::kHealth.type_name, "taut.monitor.durable", 0.0});
    dds::Reader<msg::Health>::Options ro;
    ro.qos = &qos;
    reader_ = std::make_unique<dds::Reader<msg::Health>>(*participant_, dds::topics::kHealth, ro);
  }

  // How many of the expected components are up now, given the supervisor's children.
  std::size_t up(const std::vector<launch::ChildStatus>& children) {
    std::vector<msg::Health> samples;
    reader_->take(samples, 0.0);
    for (const auto& h : samples) {
      if (h.state() != msg::STATE_UNCONFIGURED && h.state() != msg::STATE_INACTIVE)
        reported_.insert({h.component_name(), h.pid()});
    }
    std::size_t n = 0;
    for (const auto& c : children) {
      const auto it = expected_.find(c.name);
      if (it != expected_.end() && c.pid > 0 &&
          reported_.count({it->second, static_cast<std::uint32_t>(c.pid)}))
        ++n;
    }
    return n;
  }
  std::size_t expected() const { return expected_.size(); }

 private:
  std::map<std::string, std::string> expected_;  // child name -> its Health component_name
  std::set<std::pair<std::string, std::uint32_t>> reported_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::Reader<msg::Health>> reader_;
};
}  // namespace

namespace {

util::Args launch_options() {
  util::Args a;
  a.positional("FILE", "system description (YAML), e.g. deploy/systems/local.yaml")
      .option("machine", "NAME", "which machine of the file this is (needed if it has several)")
      .option("log-dir", "DIR", "also write each process's output to DIR/NAME.log")
      .number("epoch", "S",
              "shared epoch of sim time, Unix seconds (0: now); give every "
              "machine of one system the same value",
              "0", 0.0, 10000000000.0)
      .number("for", "S", "stop everything after S wall seconds (0: run until SIGINT/SIGTERM)", "0",
              0.0, 1000000000.0)
      .option("security", "DIR",
              "DDS Security directory for every process, instead of the file's security: key "
              "(made by `taut security init`)")
      .flag("quiet", "do not copy the processes' output to stdout")
      .flag("print-example", "print an example system description and exit");
  return a;
}

// The system file with --security applied, and this machine's children. Throws
// config::ConfigError naming what is wrong.
std::vector<launch::ChildSpec> load_children(const util::Args& a, launch::System& system) {
  system = launch::load_system(a.positionals().at(0));
  // The security directory: --security, else the file's key (resolved in the children's
  // environment), else TAUT_SECURITY_DIR, which the children inherit.
  if (a.has("security")) {
    system.params.security = std::filesystem::absolute(a.get("security")).string();
  }
  const bool from_env = system.params.security.empty() && !dds::default_security_dir().empty();
  if ((from_env || a.has("security")) &&
      system.params.discovery.mode == launch::Discovery::kServer) {
    throw config::ConfigError(
        {std::string(from_env ? "TAUT_SECURITY_DIR" : "--security") +
         ": Fast DDS 2.9's discovery server cannot serve secure participants, and " + system.file +
         " uses one: with security, use discovery mode simple (docs/security.md)"});
  }
  launch::LaunchOptions lo;
  lo.machine = a.get("machine");
  lo.epoch_unix_s = a.get_double("epoch");
  lo.log_dir = a.get("log-dir");
  try {
    lo.default_qos_file = dds::default_qos_file();
  } catch (const std::exception&) {
  }
  if (!lo.log_dir.empty()) ::mkdir(lo.log_dir.c_str(), 0755);
  auto children = launch::machine_children(system, lo);
  check_profiles(system, lo.default_qos_file);
  return children;
}

// Every identity this machine hands out, and the readiness reader's, is checked before any
// process starts: a bad file is named once here, not by components restarting on it. Throws
// config::ConfigError.
void check_identities(const std::vector<launch::ChildSpec>& children) {
  std::string security_dir = dds::default_security_dir();
  for (const auto& c : children) {
    for (const auto& e : c.env) {
      if (e.rfind("TAUT_SECURITY_DIR=", 0) == 0) security_dir = e.substr(e.find('=') + 1);
    }
  }
  if (!security_dir.empty()) {
    std::vector<std::string> roles{"monitor"};
    for (const auto& c : children) {
      if (const auto* role = security::role_of_binary(c.argv[0])) roles.push_back(role->name);
    }
    try {
      security::check_identities(security_dir, roles);
    } catch (const security::SecurityError& e) {
      throw config::ConfigError({"security: " + std::string(e.what())});
    }
  }
}

// Starts the processes and runs until SIGINT/SIGTERM, every process done, or `run_for_s`
// (0: no limit).
void supervise(launch::Supervisor& sup, const launch::System& system,
               const std::vector<launch::ChildSpec>& children, double run_for_s) {
  // Under systemd (Type=notify, $NOTIFY_SOCKET set): READY=1 once every component is up.
  const auto started = std::chrono::steady_clock::now();
  sup.start();
  std::unique_ptr<Readiness> readiness;
  if (launch::service_manager_listening()) {
    try {
      readiness = std::make_unique<Readiness>(system, children);
    } catch (const std::exception& e) {  // the components run; only readiness is not told
      std::fprintf(stderr, "taut launch: cannot watch Health for readiness: %s\n", e.what());
    }
  }
  const auto until = run_for_s > 0
                         ? std::chrono::system_clock::now() +
                               std::chrono::milliseconds(static_cast<long>(run_for_s * 1000))
                         : std::chrono::system_clock::time_point::max();
  while (!runtime::StopSignal::requested() && !sup.all_done() &&
         std::chrono::system_clock::now() < until) {
    if (readiness && readiness->up(sup.status()) == readiness->expected()) {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      char status[160];
      std::snprintf(status, sizeof status, "%zu components reporting Health after %.1f s",
                    readiness->expected(), s);
      launch::notify_service_manager(std::string("READY=1\nSTATUS=") + status);
      std::printf("taut launch: ready: %s\n", status);
      std::fflush(stdout);
      readiness.reset();
    }
    runtime::StopSignal::wait_until(
        std::min(until, std::chrono::system_clock::now() + std::chrono::milliseconds(200)),
        [&] { return sup.all_done(); });
  }
}

}  // namespace

int launch_system(const std::vector<std::string>& args) {
  util::Args a = launch_options();
  if (int rc = parse_or_exit(a, args, "taut launch FILE [options]",
                             "Starts this machine's processes of a system description, prefixes "
                             "and captures their output, restarts crashed ones with backoff, and "
                             "stops them all on SIGINT or SIGTERM within 2 s.",
                             false);
      rc >= 0) {
    return rc;
  }
  if (a.has("print-example")) {
    std::fputs(config::example_yaml<launch::SystemParams>().c_str(), stdout);
    return 0;
  }
  launch::System system;
  std::vector<launch::ChildSpec> children;
  try {
    children = load_children(a, system);
    check_identities(children);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut launch: %s\n", e.what());
    return 2;
  }
  if (!validate_configs(children)) return 2;

  const auto shm_before = launch::fastdds_shm_files();
  launch::Supervisor::Options so;
  so.output = a.has("quiet") ? nullptr : stdout;
  so.backoff = launch::backoff_of(system.params);
  so.on_event = [](const std::string&, const std::string&) { runtime::StopSignal::notify(); };
  launch::Supervisor sup(so);
  try {
    for (auto& c : children) sup.add(c);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut launch: %s\n", e.what());
    return 2;
  }
  std::printf(
      "taut launch: %s, machine %s: %zu processes on domain %d at warp %s\n",
      system.params.name.c_str(),
      a.get("machine").empty() ? system.params.machines[0].name.c_str() : a.get("machine").c_str(),
      children.size(), system.params.domain, config::format_number(system.params.warp).c_str());
  std::fflush(stdout);
  supervise(sup, system, children, a.get_double("for"));
  if (launch::service_manager_listening()) launch::notify_service_manager("STOPPING=1");
  const auto t0 = std::chrono::steady_clock::now();
  sup.stop();
  const double stop_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const auto shm = launch::clean_fastdds_shm(shm_before);
  int restarts = 0, failed = 0;
  for (const auto& s : sup.status()) {
    restarts += s.restarts;
    if (s.gave_up && s.last_exit != 0) ++failed;
    std::printf("taut launch: %-16s starts %d, restarts %d, last exit %d%s\n", s.name.c_str(),
                s.starts, s.restarts, s.last_exit, s.gave_up ? " (gave up)" : "");
  }
  std::printf("taut launch: stopped in %.0f ms; removed %d shared-memory files left behind\n",
              stop_ms, shm.removed_files);
  return failed > 0 ? 1 : 0;
}

}  // namespace taut::cli

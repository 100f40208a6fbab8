#include "common/launch/system.hpp"

#include <chrono>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "common/util/data_path.hpp"
#include "common/util/text.hpp"

namespace taut::launch {

void SystemParams::validate(config::Checker& c) const {
  std::set<std::string> machine_names;
  for (std::size_t m = 0; m < machines.size(); ++m) {
    const auto& machine = machines[m];
    const std::string mpath = "machines[" + std::to_string(m) + "]";
    c.require(!machine.name.empty(), mpath + ".name", "expected a machine name, got an empty one");
    c.require(machine_names.insert(machine.name).second, mpath + ".name",
              "machine name '" + machine.name + "' is used twice");
    std::set<std::string> names;
    for (std::size_t i = 0; i < machine.components.size(); ++i) {
      const auto& comp = machine.components[i];
      const std::string cpath = mpath + ".components[" + std::to_string(i) + "]";
      c.require(!comp.name.empty(), cpath + ".name", "expected a process name, got an empty one");
      c.require(comp.name != "discovery-server", cpath + ".name",
                "'discovery-server' is the launcher's own process name");
      c.require(names.insert(comp.name).second, cpath + ".name",
                "process name '" + comp.name + "' is used twice on machine '" + machine.name + "'");
      c.require(!comp.program.empty(), cpath + ".program", "expected a program, got an empty one");
    }
  }
  if (discovery.mode == Discovery::kServer) {
    c.require(machine_names.count(discovery.server_machine) > 0, "discovery.server_machine",
              "expected one of the machines' names, got '" + discovery.server_machine + "'");
    c.require(!discovery.server_address.empty(), "discovery.server_address",
              "expected an IPv4 address");
    // DDS Security derives each participant's GUID prefix from its certificate, so the server's
    // is not the one its clients compute from ROS_DISCOVERY_SERVER: in Fast DDS 2.9 no secure
    // client ever reaches it (secure discovery servers came with Fast DDS 2.10).
    c.require(security.empty(), "security",
              "Fast DDS 2.9's discovery server cannot serve secure participants: with security, "
              "use discovery mode simple (docs/security.md)");
  }
}

namespace {
// Where a relative path of a system file may be: beside the file, then where the shipped
// system files are (share/taut/systems), so that a shipped file copied elsewhere (to
// /etc/taut/system.yaml, say) still finds ../config/vehicle.yaml in share/taut/config.
std::vector<std::string> places_of(const System& s, const std::string& p) {
  if (p.empty() || p.front() == '/') return {p};
  std::vector<std::string> out{std::filesystem::path(s.dir + "/" + p).lexically_normal().string()};
  if (const std::string data = util::data_dir(); !data.empty()) {
    const std::string shipped =
        std::filesystem::path(data + "/systems/" + p).lexically_normal().string();
    if (shipped != out.front()) out.push_back(shipped);
  }
  return out;
}

// The first of places_of() that exists, else the first (whose error names them all).
std::string resolve(const System& s, const std::string& p) {
  const auto places = places_of(s, p);
  std::error_code ec;
  for (const auto& place : places) {
    if (std::filesystem::exists(place, ec)) return place;
  }
  return places.front();
}
}  // namespace

System load_system(const std::string& path) {
  System s;
  config::Source& source = s.source;
  s.params = config::load_file<SystemParams>(path, &source);
  s.file = path;
  const auto slash = path.rfind('/');
  s.dir = slash == std::string::npos ? "." : path.substr(0, slash);
  // Files the processes would fail on, one restart after another: refused here, at the line.
  std::vector<std::string> problems;
  auto check_file = [&](const std::string& key, const std::string& name) {
    if (name.empty()) return;
    if (const std::string why = config::check_regular_file(resolve(s, name)); !why.empty()) {
      std::string looked;
      for (const auto& place : places_of(s, name)) looked += (looked.empty() ? "" : ", ") + place;
      problems.push_back(path + ":" + std::to_string(source.line_of(key)) + ": " + key + ": '" +
                         name + "' " + why + " (looked at " + looked + ")");
    }
  };
  check_file("qos_file", s.params.qos_file);
  for (std::size_t m = 0; m < s.params.machines.size(); ++m) {
    const auto& comps = s.params.machines[m].components;
    for (std::size_t i = 0; i < comps.size(); ++i) {
      check_file("machines[" + std::to_string(m) + "].components[" + std::to_string(i) + "].config",
                 comps[i].config);
    }
  }
  if (!problems.empty()) throw config::ConfigError(std::move(problems));
  return s;
}

std::string qos_file_of(const System& s, const std::string& fallback) {
  return s.params.qos_file.empty() ? fallback : resolve(s, s.params.qos_file);
}

Backoff backoff_of(const SystemParams& p) {
  Backoff b;
  b.initial_s = p.restart.backoff_initial_s;
  b.max_s = p.restart.backoff_max_s;
  b.stable_after_s = p.restart.stable_after_s;
  b.max_restarts = p.restart.max_restarts;
  return b;
}

std::vector<ChildSpec> machine_children(const System& system, const LaunchOptions& options) {
  const auto& p = system.params;
  const MachineEntry* machine = nullptr;
  std::vector<std::string> names;
  for (const auto& m : p.machines) {
    names.push_back(m.name);
    if (m.name == options.machine || (options.machine.empty() && p.machines.size() == 1)) {
      machine = &m;
    }
  }
  if (!machine) {
    throw std::runtime_error(system.file + ": " +
                             (options.machine.empty()
                                  ? std::string("several machines; choose one with --machine")
                                  : "no machine named '" + options.machine + "'") +
                             " (machines: " + util::join(names, ", ") + ")");
  }
  double epoch = options.epoch_unix_s;
  if (epoch <= 0) {
    epoch =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  }
  char epoch_text[64];
  std::snprintf(epoch_text, sizeof epoch_text, "%.6f", epoch);
  std::vector<std::string> env = {
      "TAUT_DOMAIN=" + std::to_string(p.domain),
      "TAUT_WARP=" + config::format_number(p.warp),
      std::string("TAUT_EPOCH=") + epoch_text,
      "TAUT_PARTICIPANT_PROFILE=" + p.participant_profile,
  };
  if (!p.qos_file.empty()) env.push_back("TAUT_QOS_FILE=" + resolve(system, p.qos_file));
  if (!p.security.empty()) env.push_back("TAUT_SECURITY_DIR=" + resolve(system, p.security));
  const std::string server =
      p.discovery.server_address + ":" + std::to_string(p.discovery.server_port);
  if (p.discovery.mode == Discovery::kServer) env.push_back("ROS_DISCOVERY_SERVER=" + server);
  for (const auto& e : options.extra_env) env.push_back(e);

  auto log_of = [&](const std::string& name) {
    return options.log_dir.empty() ? std::string() : options.log_dir + "/" + name + ".log";
  };
  std::vector<ChildSpec> out;
  if (p.discovery.mode == Discovery::kServer && p.discovery.server_machine == machine->name) {
    ChildSpec s;
    s.name = "discovery-server";
    s.argv = {"fast-discovery-server",
              "-i",
              "0",
              "-l",
              p.discovery.server_address,
              "-p",
              std::to_string(p.discovery.server_port)};
    const std::string qos = qos_file_of(system, options.default_qos_file);
    if (!qos.empty()) {
      s.argv.push_back("-x");
      s.argv.push_back("taut.discovery_server@" + qos);
    }
    s.restart = RestartPolicy::kAlways;
    s.log_file = log_of(s.name);
    out.push_back(std::move(s));
  }
  for (const auto& c : machine->components) {
    ChildSpec s;
    s.name = c.name;
    s.argv = {c.program};
    if (!c.config.empty()) {
      s.argv.push_back("--config");
      s.argv.push_back(resolve(system, c.config));
    }
    for (const auto& a : util::split(c.args, ' ')) {
      if (!a.empty()) s.argv.push_back(a);
    }
    s.env = env;
    s.restart = parse_restart_policy(c.restart);
    s.log_file = log_of(c.name);
    s.nice = c.nice;
    s.rt_priority = c.rt_priority;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace taut::launch

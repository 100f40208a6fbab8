#include "tools/harness/live_system.hpp"

#include <pthread.h>
#include <sched.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

#include "common/analysis/stall_monitor.hpp"
#include "common/config/config.hpp"
#include "common/dds/writer.hpp"
#include "common/launch/capture.hpp"
#include "common/launch/system.hpp"
#include "common/runtime/main.hpp"
#include "common/runtime/signals.hpp"
#include "common/security/security.hpp"
#include "common/status/memory.hpp"
#include "common/util/data_path.hpp"
#include "common/util/text.hpp"
#include "tools/harness/mission_setup.hpp"
#include "tools/harness/recorder.hpp"

namespace taut::harness {
using analysis::StallMonitor;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

std::string absolute(const std::string& p) { return std::filesystem::weakly_canonical(p).string(); }

std::string example_config(const std::string& program) {
  auto r = launch::run_captured(program, {"--print-example-config"});
  if (r.status != 0) throw std::runtime_error(program + " --print-example-config failed");
  return std::move(r.out);
}

// The components' configs for this mission: each binary's complete example, with the
// mission's values put in.
void write_configs(const std::string& dir, const scenario::Mission& m, std::uint32_t seed,
                   const std::string& runner, const ConfigFiles& files, bool contacts) {
  // A checkpoint of an earlier run in this folder is not this flight's.
  std::error_code ec;
  std::filesystem::remove(dir + "/vehicle.checkpoint", ec);
  std::filesystem::remove(dir + "/vehicle.checkpoint.tmp", ec);
  for (const char* c : kComponentNames) {
    const std::string program = launch::find_program(std::string("taut-") + c, {util::exe_dir()});
    if (program.empty()) throw std::runtime_error(std::string("taut-") + c + " not found");
    YAML::Node config = mission_config(c, config_base(files, c, example_config(program)), m, seed);
    // A restarted simulator continues the flight from its last state, not from the start.
    if (std::string_view(c) == "vehicle") {
      config["checkpoint"]["file"] = absolute(dir) + "/vehicle.checkpoint";
      if (contacts) config["contacts"]["report"] = true;
    }
    YAML::Emitter e;
    e << config;
    write_file(dir + "/config/" + c + ".yaml",
               "# taut-" + std::string(c) + " config written by `taut " + runner +
                   "` for mission " + m.params.name + "\n" + e.c_str() + "\n");
  }
}

// SCHED_FIFO tiers over `base` (0: none): the control loop and the plant first, then the
// planner, then perception, whose frames are the longest cycles (up to ~15 ms here); a
// perception frame on each core then never holds the autopilot back.
int component_rt_priority(const std::string& component, int base) {
  if (base <= 0) return 0;
  const int offset = component == "vehicle" || component == "autopilot" ? 10
                     : component == "planner"                           ? 5
                                                                        : 0;
  return std::min(98, base + offset);
}

// The system this harness launches, as a system file's Params: one machine running the five
// components with their mission configs, the restart policy of any system file.
launch::SystemParams harness_system(const std::string& name, int domain, double warp,
                                    const std::string& qos, const std::string& profile, int nice,
                                    int rt_priority, const std::string& security) {
  launch::SystemParams sp;
  sp.name = name;
  sp.domain = domain;
  sp.qos_file = qos;
  sp.warp = warp;
  sp.participant_profile = profile;
  sp.security = security;
  sp.machines.assign(1, launch::MachineEntry{});
  sp.machines[0].components.clear();
  for (const char* c : kComponentNames) {
    launch::ComponentEntry e;
    e.name = c;
    e.program = std::string("taut-") + c;
    e.config = std::string("config/") + c + ".yaml";
    e.nice = nice;
    e.rt_priority = component_rt_priority(c, rt_priority);
    sp.machines[0].components.push_back(std::move(e));
  }
  return sp;
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// What the system watches while it records.
struct Watch {
  bool have_state = false;
  msg::VehicleState state;
  msg::PathStatus status = msg::PathStatus::PATH_NO_GOAL;
  double planner_time_s = 0;
  std::map<std::string, msg::Health> health;  // latest per component
  bool flying = false;
  double goal_stamp_s = -1;  // the MissionGoal of the leg flying
  scenario::MissionParams params;
  std::optional<Judged> ended;  // the leg's end, as the vehicle judged the truth
  std::function<void(const msg::Health&)> on_health;

  void operator()(const msg::VehicleState& s) {
    state = s;
    have_state = true;
    // Any later state carries the judgment, latched: a lost sample loses nothing.
    if (flying && !ended) ended = judged(s, goal_stamp_s, params);
  }
  void operator()(const msg::PlannedPath& p) {
    status = p.status();
    planner_time_s = p.planning_time_s();
  }
  void operator()(const msg::Health& h) {
    health[h.component_name()] = h;
    if (on_health) on_health(h);
  }

  static std::uint64_t misses_of(const msg::Health& h) {
    std::uint64_t n = 0;
    for (const auto& t : h.topics()) n += t.deadline_misses();
    return n;
  }
  // Each component's misses when the goal went out: the progress line counts from there, as
  // the summary does (a restarted component counts from 0 again).
  std::map<std::string, std::uint64_t> misses_at_goal;
  void mark_goal() {
    misses_at_goal.clear();
    for (const auto& [name, h] : health) misses_at_goal[name] = misses_of(h);
  }
  std::uint64_t misses_since_goal() const {
    std::uint64_t n = 0;
    for (const auto& [name, h] : health) {
      const std::uint64_t now = misses_of(h);
      const auto at = misses_at_goal.find(name);
      const std::uint64_t base = at == misses_at_goal.end() ? 0 : at->second;
      n += now >= base ? now - base : now;
    }
    return n;
  }
  bool all_active() const {
    for (const char* c : kComponentNames) {
      auto it = health.find(std::string("taut-") + c);
      if (it == health.end() || (it->second.state() != msg::ComponentState::STATE_ACTIVE &&
                                 it->second.state() != msg::ComponentState::STATE_DEGRADED)) {
        return false;
      }
    }
    return true;
  }
};
}  // namespace

namespace {
class FlyingListener : public dds::fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      dds::fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status != Info::DISCOVERED_PARTICIPANT) return;
    const std::string name = info.info.m_participantName.to_string();
    for (const char* prefix :
         {"taut-vehicle", "taut-sonar", "taut-modeller", "taut-planner", "taut-autopilot",
          "taut-run", "taut-soak", "taut-goal", "taut-replay"}) {
      if (name.rfind(prefix, 0) == 0) {
        std::lock_guard lock(mutex_);
        found_.push_back(name);
        return;
      }
    }
  }
  std::vector<std::string> found() const {
    std::lock_guard lock(mutex_);
    return found_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> found_;
};
}  // namespace

std::vector<std::string> flying_participants(const dds::ParticipantOptions& o, double wait_s) {
  FlyingListener listener;
  dds::ParticipantOptions probe = o;
  probe.name = "taut-domain-probe";
  probe.security_role = "monitor";
  probe.listener = &listener;
  {
    dds::Participant p(probe);
    // A discovery window, not a wait for a result: participants answer a new one's
    // announcement at once, and nothing tells us that nobody will.
    std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
  }
  return listener.found();
}

void validate_config_files(const ConfigFiles& files) {
  for (const auto& [component, file] : files) {
    const std::string name = "taut-" + component;
    const std::string program = launch::find_program(name, {util::exe_dir()});
    if (program.empty()) throw std::runtime_error(name + " not found");
    auto r = launch::run_captured(program, {"--validate-config", file}, true);
    while (!r.out.empty() && r.out.back() == '\n') r.out.pop_back();
    if (r.status == 0) continue;
    if (r.out.empty()) {
      r.out =
          name + " --validate-config " + file + " exited with status " + std::to_string(r.status);
    }
    throw config::ConfigError({r.out});
  }
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

LiveSystem::Options live_options(const util::Args& a, const std::string& dir,
                                 const std::string& runner) {
  LiveSystem::Options o;
  o.dir = dir;
  o.runner = runner;
  o.seed = static_cast<std::uint32_t>(a.get_int("seed"));
  o.nice = static_cast<int>(a.get_int("nice"));
  o.rt_priority = static_cast<int>(a.get_int("rt-priority"));
  o.recorder_profile = recorder_profile(a);
  o.shared_domain = a.has("shared-domain");
  return o;
}

std::string recorder_profile(const util::Args& a) {
  if (!a.get("recorder-profile").empty()) return a.get("recorder-profile");
  const auto o = runtime::runtime_options(a).participant;
  // Only our own QoS file is known to define taut.participant.udp.
  const bool ours = o.qos_file.empty() || o.qos_file == dds::default_qos_file();
  return ours && (o.profile == "taut.participant" || o.profile.empty()) ? "taut.participant.udp"
                                                                        : o.profile;
}

namespace {
// The calling thread at SCHED_FIFO `priority` (0: unchanged) while it lives; then back to
// the policy it had, on every path out.
class ScopedFifo {
 public:
  explicit ScopedFifo(int priority) {
    if (priority <= 0 || ::pthread_getschedparam(::pthread_self(), &policy_, &saved_) != 0) return;
    sched_param sp{};
    sp.sched_priority = priority;
    raised_ = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &sp) == 0;
  }
  ~ScopedFifo() {
    if (raised_) ::pthread_setschedparam(::pthread_self(), policy_, &saved_);
  }
  ScopedFifo(const ScopedFifo&) = delete;
  ScopedFifo& operator=(const ScopedFifo&) = delete;
  bool raised() const { return raised_; }

 private:
  int policy_ = SCHED_OTHER;
  sched_param saved_{};
  bool raised_ = false;
};
}  // namespace

struct LiveSystem::Impl {
  Options o;
  scenario::Mission mission;
  double warp = 1;
  int domain = 0;
  double epoch_unix_s = 0;
  runtime::Clock clock;
  std::unique_ptr<recording::RunDb> db;
  std::map<std::string, int> restarts_at_open;
  std::uint64_t lost_at_open = 0;
  std::unique_ptr<dds::Participant> participant;       // the recorder's: pass-through readers
  std::unique_ptr<dds::Participant> goal_participant;  // typed MissionGoal, so a second one
  std::unique_ptr<Recorder> recorder;
  std::unique_ptr<dds::Writer<msg::MissionGoal>> goal_writer;
  std::unique_ptr<launch::Supervisor> sup;
  StallMonitor stall_monitor;
  Watch watch;
  bool stopped = false;

  Impl(const Options& opts, const scenario::Mission& m, double w, double epoch)
      : o(opts), mission(m), warp(w), epoch_unix_s(epoch), clock(w, epoch) {}

  // Records what arrived since the last call, on a fixed period: the readers hold what
  // arrives in between (taut.recorder keeps 256 samples per topic), so the recorder wakes
  // 40 times a second instead of on every sample (each wake-up costs this host ~0.1 ms).
  void pump() {
    std::this_thread::sleep_until(next_pump);
    next_pump = std::max(next_pump + kPumpPeriod, std::chrono::steady_clock::now());
    recorder->drain(clock.now(), watch);
  }
  static constexpr std::chrono::milliseconds kPumpPeriod{25};
  std::chrono::steady_clock::time_point next_pump = std::chrono::steady_clock::now();
  // A component that exited for good (the live view's bridge is not one: a viewer that
  // cannot serve, say on a port in use, says so in its log and never ends the mission).
  std::string gave_up() const {
    for (const auto& s : sup->status()) {
      if (s.gave_up && s.name != kBridge) return s.name;
    }
    return {};
  }
  static constexpr const char* kBridge = "bridge";
  // The goal goes out once every reader of it has matched its writer: the recorder's and each
  // component's that its Health lists (under DDS Security the handshakes can take seconds).
  // Bounded: past it the goal goes anyway (the durable readers still get it) with a warning.
  void wait_for_goal_readers() {
    std::uint32_t expected = recorder ? 1 : 0;
    for (const auto& [name, h] : watch.health) {
      for (const auto& t : h.topics()) {
        if (!t.is_writer() && t.topic() == dds::topics::kMissionGoal.name) ++expected;
      }
    }
    // The count of matched readers may include viewers (taut bridge, taut topic echo), so the
    // recorder's own side is asked too.
    const auto ready = [&] {
      return goal_writer->counters().matched.load() >= expected &&
             (!recorder || recorder->goal_writers_matched() > 0);
    };
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!ready() && std::chrono::steady_clock::now() < deadline &&
           !runtime::StopSignal::requested()) {
      pump();
    }
    if (const auto matched = goal_writer->counters().matched.load(); !ready()) {
      std::fprintf(stderr,
                   "taut %s: warning: the goal goes out matched with %u of its %u readers\n",
                   o.runner.c_str(), matched, expected);
    }
  }
  // The new file is complete before the recorder moves to it, and the old one is closed only
  // after: a failure here leaves the recorder on a live database.
  void open(const std::string& path) {
    auto fresh = std::make_unique<recording::RunDb>(path, recording::RunDb::Mode::kCreate);
    fresh->set_meta("mission_file", absolute(mission.file));
    fresh->set_meta("scenario_file", absolute(mission.scenario_file));
    fresh->set_meta("runner", o.runner);
    fresh->set_meta("seed", std::to_string(o.seed));
    fresh->set_meta("warp", config::format_number(warp));
    fresh->set_meta("epoch_unix_s", config::format_number(epoch_unix_s));
    fresh->set_meta("domain", std::to_string(domain));
    if (recorder) {
      lost_at_open = recorder->lost();
      recorder->switch_to(*fresh);
    }
    db = std::move(fresh);
    if (sup) {
      for (const auto& s : sup->status()) restarts_at_open[s.name] = s.restarts;
    }
  }
  // The end of a leg (flown or not) in the recording.
  // `at_s`: when the vehicle judged it ended (the state that told us came later).
  void end(LegResult& r, std::optional<double> at_s = std::nullopt) {
    r.end_sim_s = at_s.value_or(clock.now());
    db->set_meta("end_sim_s", config::format_number(r.end_sim_s));
    db->set_meta("end_wall_s", std::to_string(wall_now()));
    db->set_meta("harness_cpu_end_s", std::to_string(runtime::process_usage().cpu_s));
    db->set_meta("outcome", std::string(to_string(r.outcome)));
    db->set_meta("reason", r.reason);
    db->commit();
  }
  // What happened to the host and the processes while this recording was open.
  void finish() {
    // The host's stall profile while this recording was open: a diagnostic beside the misses.
    db->set_meta("host_stalls", stalls_text(stall_monitor.stalls()));
    db->set_meta("host_wakeups", histograms_text(stall_monitor.histograms()));
    stall_monitor.reset();  // a soak's next leg counts afresh
    db->set_meta("stall_monitor", stall_monitor.describe());
    for (const auto& s : sup->status()) {
      db->set_meta("restarts." + s.name, std::to_string(s.restarts - restarts_at_open[s.name]));
    }
    db->set_meta("recorder_lost", std::to_string(recorder->lost() - lost_at_open));
    db->commit();
  }
};

LiveSystem::LiveSystem(const util::Args& a, const scenario::Mission& mission, const Options& o,
                       const std::string& recording) {
  // The recorder and the stall monitor run here: their pages stay resident (see memory.hpp).
  if (const std::string why = runtime::lock_memory(); !why.empty()) {
    std::fprintf(stderr, "taut %s: warning: memory not locked, the recorder may stall: %s\n",
                 o.runner.c_str(), why.c_str());
  }
  const auto opts = runtime::runtime_options(a);
  // With DDS Security, every identity this run hands out is checked before anything starts, so
  // a bad file is named here rather than by a component that then never comes up.
  const std::string security_dir =
      opts.participant.security_dir.empty() ? "" : absolute(opts.participant.security_dir);
  if (!security_dir.empty()) {
    std::vector<std::string> roles(std::begin(kComponentNames), std::end(kComponentNames));
    roles.insert(roles.end(), {"recorder", "mission", "monitor"});
    try {
      security::check_identities(security_dir, roles);
    } catch (const security::SecurityError& e) {
      throw config::ConfigError({std::string("--security: ") + e.what()});
    }
  }
  if (!o.shared_domain) {
    // Two missions on one domain cross-talk: each vehicle follows both planners.
    const auto others = flying_participants(opts.participant, 1.0);
    if (!others.empty()) {
      throw config::ConfigError({"DDS domain " + std::to_string(opts.participant.domain_id) +
                                 " is in use by another Taut system (" + util::join(others, ", ") +
                                 "): choose another --domain (or --shared-domain)"});
    }
  }
  impl_ = std::make_unique<Impl>(o, mission, opts.warp, std::floor(wall_now()));
  auto& m = *impl_;
  m.domain = opts.participant.domain_id;
  std::filesystem::create_directories(o.dir + "/config");
  std::filesystem::create_directories(o.dir + "/logs");
  write_configs(o.dir, mission, o.seed, o.runner, o.config_files, o.contacts);
  const std::string qos = opts.participant.qos_file.empty() ? dds::default_qos_file()
                                                            : absolute(opts.participant.qos_file);
  write_file(o.dir + "/system.yaml",
             "# The system `taut " + o.runner +
                 "` launched (relaunch it with `taut launch system.yaml`).\n" +
                 config::example_yaml(harness_system(
                     "taut-" + o.runner + "-" + mission.params.name, m.domain, m.warp, qos,
                     opts.participant.profile, o.nice, o.rt_priority, security_dir)));
  const auto system = launch::load_system(o.dir + "/system.yaml");
  launch::LaunchOptions lo;
  lo.epoch_unix_s = m.epoch_unix_s;
  lo.log_dir = o.dir + "/logs";
  if (opts.participant.names == dds::WireNames::kRos2) lo.extra_env.push_back("TAUT_NAMES=ros2");

  m.open(recording);
  auto recorder_opts = opts.participant;
  recorder_opts.name = "taut-" + o.runner;
  recorder_opts.security_role = "recorder";
  if (!o.recorder_profile.empty()) recorder_opts.profile = o.recorder_profile;
  {
    // The recorder's DDS threads (socket receive, events) inherit this thread's policy when
    // the participant creates them: at SCHED_FIFO one below every component, they take each
    // sample off the socket and acknowledge it at once, ahead of every normal process. This
    // thread, which writes SQLite, goes back to normal scheduling.
    const int fifo = o.rt_priority > 1 ? o.rt_priority - 1 : 0;
    ScopedFifo raised(fifo);
    if (fifo > 0 && !raised.raised()) {
      std::fprintf(stderr,
                   "taut %s: warning: recorder at normal priority (SCHED_FIFO %d refused)\n",
                   o.runner.c_str(), fifo);
    }
    m.participant = std::make_unique<dds::Participant>(recorder_opts);
    m.recorder = std::make_unique<Recorder>(*m.participant, *m.db);
  }
  recorder_opts.name += "-goal";
  recorder_opts.security_role = "mission";
  m.goal_participant = std::make_unique<dds::Participant>(recorder_opts);
  m.goal_writer = std::make_unique<dds::Writer<msg::MissionGoal>>(*m.goal_participant,
                                                                  dds::topics::kMissionGoal);

  launch::Supervisor::Options so;
  so.output = o.show_logs ? stdout : nullptr;
  so.backoff = launch::backoff_of(system.params);
  m.sup = std::make_unique<launch::Supervisor>(so);
  auto children = launch::machine_children(system, lo);
  if (o.view_port >= 0 && !children.empty()) {
    // A reader like any monitor: the components' domain, QoS and security, its own process.
    launch::ChildSpec b;
    b.name = Impl::kBridge;
    b.argv = {util::exe_dir() + "/taut",
              "bridge",
              "--port",
              std::to_string(o.view_port),
              "--bind",
              o.view_bind,
              "--max-clients",
              std::to_string(o.view_max_clients)};
    if (o.view_no_auth) b.argv.push_back("--no-auth");
    b.env = children.back().env;
    // In the environment, not the command line that every user of the host can read.
    if (!o.view_token.empty()) b.env.push_back("TAUT_BRIDGE_TOKEN=" + o.view_token);
    b.log_file = o.dir + "/logs/bridge.log";
    children.push_back(std::move(b));
  }
  for (auto& c : children) m.sup->add(c);
  // Above every component (SCHED_FIFO 1 still outranks components at a niceness).
  if (!m.stall_monitor.start(o.rt_priority > 0 ? component_rt_priority("vehicle", o.rt_priority) + 1
                                               : 1)) {
    std::fprintf(stderr,
                 "taut %s: warning: the host stall monitor runs as one thread without SCHED_FIFO "
                 "(refused)\n",
                 o.runner.c_str());
  }
  m.sup->start();
}

LiveSystem::~LiveSystem() {
  if (impl_ && !impl_->stopped) {
    try {
      stop();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "taut %s: stopping: %s\n", impl_->o.runner.c_str(), e.what());
    }
  }
}

std::string LiveSystem::wait_ready(double timeout_wall_s) {
  auto& m = *impl_;
  const auto deadline = std::chrono::system_clock::now() +
                        std::chrono::milliseconds(static_cast<long>(timeout_wall_s * 1000));
  while (!m.watch.all_active() && !runtime::StopSignal::requested() && m.gave_up().empty() &&
         std::chrono::system_clock::now() < deadline) {
    m.pump();
  }
  if (m.watch.all_active()) return {};
  if (runtime::StopSignal::requested()) return "stopped before the start";
  return "not every component reported Health in time" +
         (m.gave_up().empty() ? std::string() : " (" + m.gave_up() + " exited)");
}

LegResult LiveSystem::fly(const scenario::Mission& leg, double timeout_sim_s) {
  auto& m = *impl_;
  const auto& mp = leg.params;
  LegResult r;
  r.goal_sim_s = m.clock.now();
  m.watch.goal_stamp_s = r.goal_sim_s;
  m.watch.params = mp;
  m.watch.ended.reset();
  msg::MissionGoal g = mission_goal(leg);
  m.wait_for_goal_readers();
  m.goal_writer->write(g, r.goal_sim_s, r.goal_sim_s, r.goal_sim_s);
  m.watch.mark_goal();
  m.watch.flying = true;
  m.db->set_meta("goal_sim_s", config::format_number(r.goal_sim_s));
  m.db->set_meta("goal_wall_s", std::to_string(wall_now()));
  m.db->set_meta("harness_cpu_goal_s", std::to_string(runtime::process_usage().cpu_s));
  std::printf(
      "  %sgoal (%g, %g) sent at sim %.1f s; d_c %g m, %g m/s, current %g m/s toward %g deg\n",
      m.o.label.empty() ? "" : (m.o.label + ": ").c_str(), leg.scenario.goal.x(),
      leg.scenario.goal.y(), r.goal_sim_s, mp.clearance_m, mp.speed_mps, mp.current.speed_mps,
      mp.current.direction_deg);
  std::fflush(stdout);

  const bool tty = ::isatty(1);
  auto last_print = std::chrono::steady_clock::now() - std::chrono::hours(1);
  auto last_commit = std::chrono::steady_clock::now();
  for (bool over = false; !over;) {
    const double t = m.clock.now() - r.goal_sim_s;
    const bool paused =
        t >= m.o.pause_recorder_at_s && t < m.o.pause_recorder_at_s + m.o.pause_recorder_for_s;
    if (paused) {
      // The samples wait in the readers, and what overflows is lost.
      std::this_thread::sleep_for(Impl::kPumpPeriod);
    } else {
      m.pump();
    }
    // A transaction per half second: a crash loses at most that much of the recording, and
    // each commit rewrites the table's last pages and takes the file's locks.
    if (const auto now = std::chrono::steady_clock::now();
        now - last_commit >= std::chrono::milliseconds(500)) {
      m.db->commit();
      last_commit = now;
    }
    over = true;
    if (m.watch.ended) {
      r.outcome = m.watch.ended->outcome;
      r.reason = m.watch.ended->reason;
    } else if (t > timeout_sim_s) {
      const Judged j = timed_out(timeout_sim_s, 0);
      r.outcome = j.outcome;
      r.reason = j.reason;
    } else if (runtime::StopSignal::requested()) {
      r.outcome = Outcome::kInterrupted;
      r.reason = "stopped by signal";
    } else if (const auto gone = m.gave_up(); !gone.empty()) {
      r.outcome = Outcome::kFailed;
      r.reason = gone + " exited and was not restarted";
    } else {
      over = false;
    }
    const auto now = std::chrono::steady_clock::now();
    if (m.watch.have_state &&
        (now - last_print > std::chrono::milliseconds(tty ? 250 : 5000) || over)) {
      last_print = now;
      const auto& s = m.watch.state;
      const double dist = std::hypot(s.truth().x_m() - leg.scenario.goal.x(),
                                     s.truth().y_m() - leg.scenario.goal.y());
      std::printf(
          "%s%s%st %7.1f s  to goal %6.1f m  u %4.2f m/s  psi %6.1f deg  misses %llu  "
          "plan %5.2f ms  %s%s",
          tty ? "\r\033[K  " : "  ", m.o.label.c_str(), m.o.label.empty() ? "" : "  ", t, dist,
          s.u_mps(), s.truth().psi_rad() / kDeg,
          static_cast<unsigned long long>(m.watch.misses_since_goal()),
          m.watch.planner_time_s * 1e3, std::string(msg::enum_name(m.watch.status)).c_str(),
          tty ? "" : "\n");
      std::fflush(stdout);
    }
  }
  if (tty) std::printf("\n");
  m.watch.flying = false;
  m.end(r, m.watch.ended ? std::optional<double>(m.watch.ended->at_s) : std::nullopt);
  return r;
}

void LiveSystem::abandon(Outcome outcome, const std::string& reason) {
  LegResult r;
  r.outcome = outcome;
  r.reason = reason;
  impl_->end(r);
}

void LiveSystem::record_to(const std::string& path) {
  auto& m = *impl_;
  m.pump();
  m.finish();
  m.open(path);
}

void LiveSystem::set_meta(const std::string& key, const std::string& value) {
  impl_->db->set_meta(key, value);
}

double LiveSystem::stop() {
  auto& m = *impl_;
  if (m.stopped) return 0;
  m.stopped = true;
  // Stop the components (they publish a final Health), then record what is still in flight.
  const auto t0 = std::chrono::steady_clock::now();
  m.sup->stop();
  const double stop_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  for (int i = 0; i < 8; ++i) m.pump();
  m.stall_monitor.stop();
  m.db->set_meta("stop_ms", config::format_number(stop_ms));
  m.finish();
  return stop_ms;
}

void LiveSystem::set_label(std::string label) { impl_->o.label = std::move(label); }
void LiveSystem::on_health(std::function<void(const msg::Health&)> f) {
  impl_->watch.on_health = std::move(f);
}
const runtime::Clock& LiveSystem::clock() const { return impl_->clock; }
std::vector<launch::ChildStatus> LiveSystem::processes() const { return impl_->sup->status(); }
std::uint64_t LiveSystem::recorded() const { return impl_->recorder->recorded(); }

}  // namespace taut::harness

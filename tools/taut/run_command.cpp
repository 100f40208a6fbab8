// taut run MISSION.yaml: launch the whole system here, fly the mission, record, summarize.
#include <sys/stat.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>

#include "commands.hpp"
#include "common/dds/writer.hpp"
#include "common/launch/shm.hpp"
#include "common/launch/supervisor.hpp"
#include "common/launch/system.hpp"
#include "common/runtime/clock.hpp"
#include "common/runtime/data_path.hpp"
#include "common/runtime/memory.hpp"
#include "mission_setup.hpp"
#include "recorder.hpp"
#include "stall_monitor.hpp"
#include "run_analysis.hpp"
#include "run_plots.hpp"
#include "tool_support.hpp"

namespace taut::cli {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

std::string absolute(const std::string& p) { return std::filesystem::weakly_canonical(p).string(); }

std::string capture(const std::string& cmd) {
  std::string out;
  if (run_capture(cmd, out) != 0) throw std::runtime_error("'" + cmd + "' failed");
  return out;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error("cannot write " + path);
}

// The components' configs for this mission: each binary's complete example, with the
// mission's values put in.
void write_configs(const std::string& dir, const scenario::Mission& m, std::uint32_t seed) {
  for (const char* c : kComponentNames) {
    const std::string program = launch::find_program(std::string("taut-") + c, {launch::self_dir()});
    if (program.empty()) throw std::runtime_error(std::string("taut-") + c + " not found");
    YAML::Emitter e;
    e << mission_config(c, capture("'" + program + "' --print-example-config"), m, seed);
    write_file(dir + "/config/" + c + ".yaml", "# taut-" + std::string(c) +
                                                   " config written by `taut run` for mission " +
                                                   m.params.name + "\n" + e.c_str() + "\n");
  }
}

std::string system_yaml(const std::string& name, int domain, double warp, const std::string& qos,
                        const std::string& profile, int nice) {
  std::ostringstream o;
  o << "# The system `taut run` launched (relaunch it with `taut launch system.yaml`).\n"
    << "name: " << name << "\ndomain: " << domain << "\nqos_file: \"" << qos << "\"\nwarp: "
    << config::format_number(warp) << "\nparticipant_profile: " << profile << "\n"
    << "discovery: {mode: simple, server_machine: \"\", server_address: 127.0.0.1, server_port: 11811}\n"
    << "restart: {backoff_initial_s: 0.5, backoff_max_s: 4, stable_after_s: 30, max_restarts: 5}\n"
    << "machines:\n  - name: local\n    components:\n";
  for (const char* c : kComponentNames) {
    o << "      - {name: " << c << ", program: taut-" << c << ", config: config/" << c
      << ".yaml, args: \"\", restart: on-failure, nice: " << nice << "}\n";
  }
  return o.str();
}

double wall_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string path_status(msg::PathStatus s) { return std::string(msg::enum_name(s)); }

// What the run watches while it records.
struct Watch {
  bool have_state = false;
  msg::VehicleState state;
  msg::PathStatus status = msg::PathStatus::PATH_NO_GOAL;
  double planner_time_s = 0;
  std::map<std::string, msg::Health> health;  // latest per component
  bool goal_sent = false;
  MissionJudge judge;
  explicit Watch(const scenario::Mission& m) : judge(m) {}

  void operator()(const msg::VehicleState& s) {
    state = s;
    have_state = true;
    if (goal_sent) judge.check(s);
  }
  void operator()(const msg::PlannedPath& p) {
    status = p.status();
    planner_time_s = p.planning_time_s();
  }
  void operator()(const msg::Health& h) { health[h.component_name()] = h; }
  template <class T>
  void operator()(const T&) {}

  std::uint64_t deadline_misses() const {
    std::uint64_t n = 0;
    for (const auto& [name, h] : health) {
      for (const auto& t : h.topics()) n += t.deadline_misses();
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

int run_mission(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("MISSION", "mission file, e.g. deploy/missions/fig6a.yaml")
      .option("out", "DIR", "run folder (default: runs/MISSION-YYYYmmdd-HHMMSS)")
      .option("timeout", "S", "end the run after S seconds of sim time (default: the mission's)",
              "0")
      .option("start-timeout", "S", "wall seconds to wait for every component's first Health",
              "30")
      .option("seed", "S", "random seed of the sonar noise, the current and the navigation "
                           "errors (0: the configs' own)", "0")
      .option("nice", "N", "niceness of the component processes: below the recorder's 0 they "
                           "win the CPU from it (needs root or CAP_SYS_NICE)", "-5")
      .flag("show-logs", "also copy the components' output to stdout (always in DIR/logs)")
      .flag("no-plots", "do not draw the plots");
  if (int rc = parse_or_exit(a, args, "taut run MISSION.yaml [options]",
                             "Launches the five components here over DDS, publishes the mission's "
                             "goal, shows progress, and ends at the goal, at a collision or at the "
                             "timeout. Writes a run folder: recording.sqlite (every sample), "
                             "summary.json, summary.txt, map and heading plots (PNG, SVG), the "
                             "configs and the logs.\nExit status: 0 goal reached, 3 collision, "
                             "4 timeout, 5 a component failed, 130 interrupted, 2 bad input.");
      rc >= 0) {
    return rc;
  }
  scenario::Mission mission;
  try {
    mission = scenario::load_mission(runtime::find_data_file(a.positionals().at(0)));
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut run: %s\n", e.what());
    return 2;
  }
  if (const std::string why = runtime::lock_memory(); !why.empty()) {
    std::fprintf(stderr, "taut run: warning: memory not locked, the recorder may stall: %s\n",
                 why.c_str());
  }
  const auto& mp = mission.params;
  const auto opts = runtime::runtime_options(a);
  const double warp = opts.warp;
  const double timeout_s = a.get_double("timeout") > 0 ? a.get_double("timeout") : mp.timeout_s;
  const std::string dir = a.get("out").empty() ? "runs/" + mp.name + "-" + local_timestamp() : a.get("out");
  std::printf("taut run: mission %s (%s), warp %g, DDS domain %d\n  run folder %s\n",
              mp.name.c_str(), mp.description.c_str(), warp, opts.participant.domain_id, dir.c_str());
  std::fflush(stdout);

  const auto shm_before = launch::fastdds_shm_files();
  int exit_code = 0;
  std::string outcome, reason;
  try {
    std::filesystem::create_directories(dir + "/config");
    std::filesystem::create_directories(dir + "/logs");
    write_configs(dir, mission, static_cast<std::uint32_t>(a.get_int("seed")));
    const std::string qos = opts.participant.qos_file.empty() ? dds::default_qos_file()
                                                              : absolute(opts.participant.qos_file);
    write_file(dir + "/system.yaml", system_yaml("taut-run-" + mp.name, opts.participant.domain_id,
                                                 warp, qos, opts.participant.profile,
                                                 static_cast<int>(a.get_int("nice"))));
    const auto system = launch::load_system(dir + "/system.yaml");
    launch::LaunchOptions lo;
    lo.epoch_unix_s = std::floor(wall_now());
    lo.log_dir = dir + "/logs";
    const runtime::Clock clock(warp, lo.epoch_unix_s);

    recording::RunDb db(dir + "/recording.sqlite", recording::RunDb::Mode::kCreate);
    db.set_meta("mission_file", absolute(mission.file));
    db.set_meta("scenario_file", absolute(mission.scenario_file));
    db.set_meta("runner", "run");
    db.set_meta("seed", a.get("seed"));
    db.set_meta("warp", config::format_number(warp));
    db.set_meta("epoch_unix_s", config::format_number(lo.epoch_unix_s));
    db.set_meta("domain", std::to_string(opts.participant.domain_id));

    auto participant = tool_participant(a, "taut-run");
    DataSignal signal;
    Recorder recorder(*participant, db, signal.callback());
    dds::Writer<msg::MissionGoal> goal_writer(*participant, dds::topics::kMissionGoal);

    launch::Supervisor::Options so;
    so.output = a.has("show-logs") ? stdout : nullptr;
    so.backoff = launch::backoff_of(system.params);
    launch::Supervisor sup(so);
    for (auto& c : launch::machine_children(system, lo)) sup.add(c);
    StallMonitor stall_monitor;
    stall_monitor.start();
    sup.start();

    Watch watch(mission);
    auto pump = [&] {
      signal.clear();
      recorder.drain(clock.now(), watch);
    };
    auto gave_up = [&]() -> std::string {
      for (const auto& s : sup.status()) {
        if (s.gave_up) return s.name;
      }
      return {};
    };

    // Wait for every component, then send the goal.
    const auto start_deadline = std::chrono::system_clock::now() +
                                std::chrono::milliseconds(static_cast<long>(a.get_double("start-timeout") * 1000));
    while (!watch.all_active() && !runtime::StopSignal::requested() && gave_up().empty() &&
           std::chrono::system_clock::now() < start_deadline) {
      signal.wait_for(std::chrono::milliseconds(50));
      pump();
    }
    const double goal_sim = clock.now();
    if (!watch.all_active()) {
      outcome = runtime::StopSignal::requested() ? "interrupted" : "failed";
      reason = runtime::StopSignal::requested() ? "stopped before the start"
                                                : "not every component reported Health in time" +
                                                      (gave_up().empty() ? "" : " (" + gave_up() + " exited)");
    } else {
      msg::MissionGoal g;
      g.mission_id(mp.name);
      g.goal_m().x(mission.scenario.goal.x());
      g.goal_m().y(mission.scenario.goal.y());
      g.goal_tolerance_m(mp.goal_tolerance_m);
      g.desired_speed_mps(mp.speed_mps);
      g.clearance_m(mp.clearance_m);
      g.current_speed_mps(mp.current.speed_mps);
      g.current_direction_rad(mp.current.direction_deg * kDeg);
      g.use_current_estimate(mp.current.use_estimate);
      goal_writer.write(g, goal_sim, goal_sim);
      watch.goal_sent = true;
      db.set_meta("goal_sim_s", config::format_number(goal_sim));
      db.set_meta("goal_wall_s", std::to_string(wall_now()));
      std::printf("  goal (%g, %g) sent at sim %.1f s; d_c %g m, %g m/s, current %g m/s toward %g deg\n",
                  mission.scenario.goal.x(), mission.scenario.goal.y(), goal_sim, mp.clearance_m,
                  mp.speed_mps, mp.current.speed_mps, mp.current.direction_deg);
      std::fflush(stdout);
    }

    const bool tty = ::isatty(1);
    auto last_print = std::chrono::steady_clock::now() - std::chrono::hours(1);
    while (outcome.empty()) {
      signal.wait_for(std::chrono::milliseconds(50));
      pump();
      db.commit();
      const double t = clock.now() - goal_sim;
      if (watch.judge.collided()) {
        outcome = "collision";
        reason = "the true position came within " + config::format_number(mp.collision_distance_m) +
                 " m of a true obstacle";
      } else if (watch.judge.reached()) {
        outcome = "goal_reached";
        reason = "within " + config::format_number(mp.goal_tolerance_m) + " m of the goal";
      } else if (t > timeout_s) {
        outcome = "timeout";
        reason = "goal not reached after " + config::format_number(timeout_s) + " s (sim)";
      } else if (runtime::StopSignal::requested()) {
        outcome = "interrupted";
        reason = "stopped by signal";
      } else if (const auto g = gave_up(); !g.empty()) {
        outcome = "failed";
        reason = g + " exited and was not restarted";
      }
      const auto now = std::chrono::steady_clock::now();
      if (watch.have_state && (now - last_print > std::chrono::milliseconds(tty ? 250 : 5000) || !outcome.empty())) {
        last_print = now;
        const auto& s = watch.state;
        const double dist = std::hypot(s.truth().x_m() - mission.scenario.goal.x(), s.truth().y_m() - mission.scenario.goal.y());
        std::printf("%st %7.1f s  to goal %6.1f m  u %4.2f m/s  psi %6.1f deg  misses %llu  plan %5.2f ms  %s%s",
                    tty ? "\r\033[K  " : "  ", t, dist, s.u_mps(), s.truth().psi_rad() / kDeg,
                    static_cast<unsigned long long>(watch.deadline_misses()),
                    watch.planner_time_s * 1e3, path_status(watch.status).c_str(), tty ? "" : "\n");
        std::fflush(stdout);
      }
    }
    if (tty) std::printf("\n");
    const double end_sim = clock.now();
    const double end_wall = wall_now();
    // Stop the components (they publish a final Health), then record what is still in flight.
    const auto t0 = std::chrono::steady_clock::now();
    sup.stop();
    const double stop_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    for (int i = 0; i < 5; ++i) {
      signal.wait_for(std::chrono::milliseconds(40));
      pump();
    }
    db.set_meta("end_sim_s", config::format_number(end_sim));
    db.set_meta("end_wall_s", std::to_string(end_wall));
    db.set_meta("outcome", outcome);
    db.set_meta("reason", reason);
    db.set_meta("stop_ms", config::format_number(stop_ms));
    db.set_meta("recorder_lost", std::to_string(recorder.lost()));
    stall_monitor.stop();
    std::string stalls;
    for (const auto& st : stall_monitor.stalls()) {
      char b[64];
      std::snprintf(b, sizeof b, "%s%.6f,%.6f", stalls.empty() ? "" : ";", st.start_wall_s, st.duration_s);
      stalls += b;
    }
    db.set_meta("host_stalls", stalls);
    for (const auto& s : sup.status()) db.set_meta("restarts." + s.name, std::to_string(s.restarts));
    db.commit();
    std::printf("  %s: %s; %llu samples recorded; all stopped in %.0f ms\n", outcome.c_str(),
                reason.c_str(), static_cast<unsigned long long>(recorder.recorded()), stop_ms);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "taut run: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut run: %s\n", e.what());
    return 5;
  }
  const auto shm = launch::clean_fastdds_shm(shm_before);
  if (shm.removed_files > 0) {
    std::printf("  removed %d shared-memory files left by our processes\n", shm.removed_files);
  }

  try {
    const auto out = write_run_outputs(load_run(dir + "/recording.sqlite"), mission, dir, !a.has("no-plots"));
    std::printf("\n%s", out.text.c_str());
    for (const auto& f : out.plots) std::printf("  plot %s\n", f.c_str());
    std::printf("  summary %s/summary.txt, %s/summary.json\n", dir.c_str(), dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut run: summary: %s\n", e.what());
    exit_code = 5;
  }
  if (outcome == "goal_reached") return exit_code;
  if (outcome == "collision") return 3;
  if (outcome == "timeout") return 4;
  if (outcome == "interrupted") return 130;
  return 5;
}

int plot_run(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("RUN", "run folder written by `taut run`")
      .option("mission", "FILE", "mission file (default: the one the run recorded)");
  if (int rc = parse_or_exit(a, args, "taut plot RUN [options]",
                             "Redraws a run's map and heading plots and rewrites its summary from "
                             "the recording.",
                             false);
      rc >= 0) {
    return rc;
  }
  const std::string dir = a.positionals().at(0);
  try {
    const RunData data = load_run(dir + "/recording.sqlite");
    std::string mission_file = a.get("mission");
    if (mission_file.empty()) {
      auto it = data.meta.find("mission_file");
      if (it == data.meta.end()) throw std::runtime_error(dir + ": the recording names no mission; give --mission");
      mission_file = it->second;
    }
    const auto mission = scenario::load_mission(mission_file);
    for (const auto& f : write_run_outputs(data, mission, dir, true).plots) std::printf("%s\n", f.c_str());
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut plot: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace taut::cli

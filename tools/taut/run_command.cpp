// taut run MISSION.yaml: launch the whole system here, fly the mission, record, summarize.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "commands.hpp"
#include "common/foxglove/access.hpp"
#include "common/launch/shm.hpp"
#include "common/launch/supervisor.hpp"
#include "common/recording/mcap_export.hpp"
#include "common/recording/mcap_reader.hpp"
#include "common/summaries/run_analysis.hpp"
#include "common/summaries/run_plots.hpp"
#include "tool_support.hpp"
#include "tools/bridge/scene_stream.hpp"
#include "tools/harness/live_system.hpp"
#include "tools/harness/mission_setup.hpp"

namespace taut::cli {

namespace {
// Why the live view cannot listen on bind:port ("" when it can): checked before the flight,
// since the bridge, a process of its own, would only say so in its log.
std::string view_port_taken(const std::string& bind, int port) {
  in_addr ip{};
  if (::inet_pton(AF_INET, bind == "localhost" ? "127.0.0.1" : bind.c_str(), &ip) != 1)
    return "--view-bind " + bind + ": expected an IPv4 address";
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const int on = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);  // as the bridge does
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr = ip;
  std::string why;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd, 1) != 0)
    why = "--view-port " + std::to_string(port) + ": cannot listen on " + bind + ":" +
          std::to_string(port) + " (" + std::strerror(errno) + "); choose another port";
  ::close(fd);
  return why;
}

// Prints the live map's address, and opens it with xdg-open when there is a display (no shell:
// the program is run directly, and not waited for).
void open_view(const std::string& bind, int port, const std::string& token) {
  const std::string query = token.empty() ? "" : "?token=" + token;
  const std::string url = "http://" + (bind == "0.0.0.0" ? std::string("127.0.0.1") : bind) + ":" +
                          std::to_string(port) + "/" + query;
  std::printf("  live map at %s (Foxglove: ws://%s:%d/%s; logs/bridge.log)\n", url.c_str(),
              bind.c_str(), port, query.c_str());
  std::fflush(stdout);
  const std::string opener = launch::find_program("xdg-open", {});
  if (opener.empty() || (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY"))) return;
  char* argv[] = {const_cast<char*>(opener.c_str()), const_cast<char*>(url.c_str()), nullptr};
  pid_t pid = 0;
  if (::posix_spawn(&pid, opener.c_str(), nullptr, nullptr, argv, environ) != 0) {
    std::printf("  (xdg-open could not be started: open the address yourself)\n");
  }
}
}  // namespace

namespace {

util::Args run_options() {
  util::Args a;
  a.positional("MISSION", "mission file, e.g. deploy/missions/fig6a.yaml")
      .option("out", "DIR", "run folder (default: runs/MISSION-YYYYmmdd-HHMMSS)")
      .number("timeout", "S", "end the run after S seconds of sim time (0: the mission's timeout)",
              "0", 0.0, 1000000.0)
      .number("start-timeout", "S", "wall seconds to wait for every component's first Health", "30",
              0.01, 3600.0)
      .integer("seed", "S",
               "random seed of the sonar noise, the current and the navigation "
               "errors (0: the configs' own)",
               "0", 0, 4294967295L)
      .integer("nice", "N",
               "niceness of the component processes: below the recorder's 0 they "
               "win the CPU from it (needs root or CAP_SYS_NICE)",
               "-5", -20, 19)
      .integer("rt-priority", "P",
               "1-88: run the component processes SCHED_FIFO, ahead of every "
               "normal process: sonar and modeller at P, planner P+5, vehicle "
               "and autopilot P+10 (needs root or CAP_SYS_NICE); 0: normal "
               "scheduling",
               "20", 0, 88)
      .flag("shared-domain",
            "skip the check that no other Taut system (components, taut run, taut goal) is on "
            "the domain")
      .option("recorder-profile", "NAME",
              "participant profile of the recorder and the goal "
              "writer (default: taut.participant.udp with the default "
              "--participant-profile, else that profile)",
              "")
      .option("pause-recorder", "AT,FOR",
              "fault injection: the recorder takes nothing for FOR "
              "seconds from AT seconds after the goal (sim time); the "
              "outcome must not depend on it, and the summary says "
              "what the recording lost",
              "")
      .option("config", "COMPONENT=FILE[,...]",
              "start a component's config from FILE instead of the built-in defaults (the "
              "mission's values still go on top: scenario, start, current, navigation errors, "
              "seeds), e.g. sonar=harsh-sonar.yaml",
              "")
      .flag("contacts",
            "the vehicle simulator reports the scenario's moving obstacles on taut/contacts "
            "(contacts.report: as AIS would, true outline, position and velocity, once a "
            "second) to the modeller and the planner")
      .flag("show-logs", "also copy the components' output to stdout (always in DIR/logs)")
      .flag("no-plots", "do not draw the plots")
      .flag("view",
            "watch it live: run `taut bridge` beside the components and print the live map's "
            "address (opened in a browser when there is a display)")
      .integer("view-port", "N", "--view: port of the live map and of Foxglove's WebSocket", "8765",
               1, 65535)
      .option("view-bind", "ADDR",
              "--view: address to serve on (0.0.0.0: every interface; beyond loopback a token "
              "is made and printed in the address)",
              "127.0.0.1")
      .integer("view-max-clients", "N", "--view: viewers served at once", "16", 1, 1024)
      .flag("view-no-auth", "--view: serve beyond loopback without a token")
      .flag("mcap",
            "also write the recording as recording.mcap in the run folder, with the scene, for "
            "Foxglove (as `taut export --mcap`; about 0.8 times the SQLite file's size)");
  return a;
}

struct Pause {
  double at_s = 0, for_s = 0;
};

// Launches the system, flies the mission, stops it; the outcome. Throws what the launch and
// the flight throw (config::ConfigError: bad input).
harness::Outcome fly_live(const util::Args& a, const scenario::Mission& mission,
                          const std::string& dir, const harness::ConfigFiles& config_files,
                          Pause pause, double timeout_s) {
  harness::Outcome outcome = harness::Outcome::kFailed;
  harness::LiveSystem::Options lo = harness::live_options(a, dir, "run");
  lo.show_logs = a.has("show-logs");
  lo.config_files = config_files;
  lo.contacts = a.has("contacts");
  lo.pause_recorder_at_s = pause.at_s;
  lo.pause_recorder_for_s = pause.for_s;
  if (a.has("view")) {
    lo.view_port = static_cast<int>(a.get_int("view-port"));
    lo.view_bind = a.get("view-bind");
    lo.view_max_clients = static_cast<int>(a.get_int("view-max-clients"));
    if (!foxglove::is_loopback(lo.view_bind) && !a.has("view-no-auth"))
      lo.view_token = foxglove::make_token();
    if (a.has("view-no-auth")) lo.view_no_auth = true;
  }
  harness::LiveSystem sys(a, mission, lo, dir + "/recording.sqlite");
  std::printf("  run folder %s\n", dir.c_str());  // made: the start was not refused
  std::fflush(stdout);
  if (a.has("view")) open_view(lo.view_bind, lo.view_port, lo.view_token);
  std::string reason = sys.wait_ready(a.get_double("start-timeout"));
  if (!reason.empty()) {
    outcome = runtime::StopSignal::requested() ? harness::Outcome::kInterrupted
                                               : harness::Outcome::kFailedToStart;
    sys.abandon(outcome, reason);
  } else {
    const harness::LegResult r = sys.fly(mission, timeout_s);
    outcome = r.outcome;
    reason = r.reason;
  }
  const double stop_ms = sys.stop();
  std::printf("  %s: %s; %llu samples recorded; all stopped in %.0f ms\n",
              std::string(to_string(outcome)).c_str(), reason.c_str(),
              static_cast<unsigned long long>(sys.recorded()), stop_ms);
  return outcome;
}

// The summary, the plots and (--mcap) the MCAP file from the run's recording: 0, or 5 if one
// could not be written.
int write_outputs(const util::Args& a, const scenario::Mission& mission, const std::string& dir) {
  int exit_code = 0;
  try {
    const auto out = analysis::write_run_outputs(analysis::load_run(dir + "/recording.sqlite"),
                                                 mission, dir, !a.has("no-plots"));
    std::printf("\n%s", out.text.c_str());
    for (const auto& f : out.plots) std::printf("  plot %s\n", f.c_str());
    std::printf("  summary %s/summary.txt, %s/summary.json\n", dir.c_str(), dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut run: summary: %s\n", e.what());
    exit_code = 5;
  }
  if (a.has("mcap")) {
    try {
      const recording::RunDb db(dir + "/recording.sqlite", recording::RunDb::Mode::kRead);
      const auto scene = bridge::mcap_scene(std::nullopt);
      const auto r = recording::export_mcap(db, dir + "/recording.mcap", &scene);
      std::printf("  MCAP %s/recording.mcap: %llu messages (Foxglove opens it)\n", dir.c_str(),
                  static_cast<unsigned long long>(r.messages));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "taut run: MCAP: %s\n", e.what());
      exit_code = 5;
    }
  }
  return exit_code;
}

}  // namespace

int run_mission(const std::vector<std::string>& args) {
  util::Args a = run_options();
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
  if (!harness::load_mission_or_report("taut run", a.positionals().at(0), mission)) return 2;
  const auto& mp = mission.params;
  const auto opts = runtime::runtime_options(a);
  const double warp = opts.warp;
  if (!warp_supported("taut run", opts)) return 2;
  Pause pause;
  if (!a.get("pause-recorder").empty() &&
      (!parse_pair(a.get("pause-recorder"), pause.at_s, pause.for_s) || pause.at_s < 0 ||
       pause.for_s <= 0)) {
    std::fprintf(
        stderr,
        "taut run: --pause-recorder: expected AT,FOR in seconds of sim time (AT >= 0, FOR > 0), "
        "got '%s'\n",
        a.get("pause-recorder").c_str());
    return 2;
  }
  harness::ConfigFiles config_files;
  try {
    config_files = harness::parse_config_files(a.get("config"));
    harness::validate_config_files(config_files);
  } catch (const std::exception& e) {  // std::invalid_argument, config::ConfigError
    std::fprintf(stderr, "taut run: %s\n", e.what());
    return 2;
  }
  if (a.has("view")) {
    if (const std::string why =
            view_port_taken(a.get("view-bind"), static_cast<int>(a.get_int("view-port")));
        !why.empty()) {
      std::fprintf(stderr, "taut run: %s\n", why.c_str());
      return 2;
    }
  }
  const double timeout_s = a.get_double("timeout") > 0 ? a.get_double("timeout") : mp.timeout_s;
  const std::string dir =
      a.get("out").empty() ? "runs/" + mp.name + "-" + local_timestamp() : a.get("out");
  std::printf("taut run: mission %s (%s), warp %g, DDS domain %d\n", mp.name.c_str(),
              mp.description.c_str(), warp, opts.participant.domain_id);
  std::fflush(stdout);

  const auto shm_before = launch::fastdds_shm_files();
  harness::Outcome outcome = harness::Outcome::kFailed;
  try {
    outcome = fly_live(a, mission, dir, config_files, pause, timeout_s);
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

  const int exit_code = write_outputs(a, mission, dir);
  return outcome == harness::Outcome::kGoalReached ? exit_code : harness::exit_status(outcome);
}

int plot_run(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("RUN",
               "run folder written by `taut run` (its recording.sqlite, or recording.mcap), or a "
               "recording file (SQLite or MCAP): the plots go beside it")
      .option("mission", "FILE", "mission file (default: the one the run recorded)");
  if (int rc = parse_or_exit(a, args, "taut plot RUN [options]",
                             "Redraws a run's map and heading plots and rewrites its summary from "
                             "the recording.",
                             false);
      rc >= 0) {
    return rc;
  }
  // A run folder, or a recording file whose folder gets the plots.
  const std::string run = a.positionals().at(0);
  const std::string recording_file = recording::recording_in(run);
  std::string dir = run;
  if (recording_file == run) {
    dir = std::filesystem::path(run).parent_path().string();
    if (dir.empty()) dir = ".";
  }
  try {
    const analysis::RunData data = analysis::load_run(recording_file);
    std::string mission_file = a.get("mission");
    if (mission_file.empty()) {
      auto it = data.meta.find("mission_file");
      if (it == data.meta.end())
        throw std::runtime_error(dir + ": the recording names no mission; give --mission");
      mission_file = it->second;
    }
    auto mission = scenario::load_mission(mission_file);
    if (data.meta.count("reversed") && data.meta.at("reversed") == "1")
      mission = harness::return_leg(mission);  // a soak's way back
    for (const auto& f : analysis::write_run_outputs(data, mission, dir, true).plots)
      std::printf("%s\n", f.c_str());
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

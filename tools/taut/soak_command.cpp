// taut soak --minutes N: one system, launched once, flies a mission there and back for N wall
// minutes; deadline misses, ping age and planner time over every leg, and each process's CPU
// and RSS over time (its growth per hour) from their Health.
#include <cstdio>

#include "commands.hpp"
#include "tool_support.hpp"
#include "tools/harness/live_system.hpp"
#include "tools/harness/mission_setup.hpp"
#include "tools/harness/soak.hpp"

namespace taut::cli {

int soak(const std::vector<std::string>& args) {
  util::Args a;
  a.number("minutes", "N", "wall minutes to keep flying (the last leg is cut at the end)", "1",
           0.01, 100000.0)
      .option("mission", "FILE", "mission to fly there and back", "deploy/missions/fig6a.yaml")
      .option("out", "DIR",
              "soak folder: config/, logs/, leg-N/ (summary of each leg), "
              "soak.txt, soak.json, processes.csv, rss and cpu plots",
              "runs/soak")
      .integer("seed", "S",
               "random seed of the sonar noise, the current and the navigation "
               "errors (0: the configs' own)",
               "0", 0, 4294967295L)
      .integer("nice", "N", "niceness of the component processes", "-5", -20, 19)
      .integer("rt-priority", "P",
               "1-88: SCHED_FIFO for the component processes as `taut run` "
               "sets it (sonar, modeller P; planner P+5; vehicle, autopilot "
               "P+10); 0: normal scheduling",
               "20", 0, 88)
      .number("start-timeout", "S", "wall seconds to wait for every component's first Health", "30",
              0.01, 3600.0)
      .flag("shared-domain", "skip the check that no other Taut system is on the domain")
      .option("recorder-profile", "NAME",
              "participant profile of the recorder and the goal "
              "writer (default: "
              "taut.participant.udp with the default "
              "--participant-profile, else that profile)",
              "")
      .option("config", "COMPONENT=FILE[,...]",
              "start a component's config from FILE instead of the built-in defaults (the "
              "mission's values still go on top)",
              "")
      .flag("plots", "draw each leg's map and heading plots")
      .flag("keep-recordings", "keep every leg's recording.sqlite (about 2 MB per sim second)");
  if (int rc =
          parse_or_exit(a, args, "taut soak [options]",
                        "Launches the five components once and flies the mission there and "
                        "back (start to goal, goal to start, ...) for N wall minutes at --warp "
                        "W, with the same processes throughout. Reports deadline misses per "
                        "topic (raw, from Health and the recordings) beside the host's stall "
                        "profile, ping age and planner time percentiles over all legs, each "
                        "leg's outcome, and each process's CPU and RSS over time with RSS "
                        "growth per hour (fitted after the first leg). Exit 0 when every leg "
                        "reached its goal (the last may be cut by the end), the misses stayed "
                        "within the budget (50 per 10,000 samples), no sample went missing, no "
                        "SAFE_HOLD and no restart.");
      rc >= 0) {
    return rc;
  }
  harness::SoakOptions o;
  o.minutes = a.get_double("minutes");  // > 0: the parser checked its range
  scenario::Mission mission;
  if (!harness::load_mission_or_report("taut soak", a.get("mission"), mission)) return 2;
  if (!warp_supported("taut soak", runtime::runtime_options(a))) return 2;  // before any removal
  o.dir = a.get("out");
  o.live = harness::live_options(a, o.dir, "soak");
  try {
    o.live.config_files = harness::parse_config_files(a.get("config"));
    harness::validate_config_files(o.live.config_files);
  } catch (const std::exception& e) {  // std::invalid_argument, config::ConfigError
    std::fprintf(stderr, "taut soak: %s\n", e.what());
    return 2;
  }
  o.start_timeout_s = a.get_double("start-timeout");
  o.plots = a.has("plots");
  o.keep_recordings = a.has("keep-recordings");
  analysis::SoakReport r;
  try {
    r = harness::soak(a, mission, o);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "taut soak: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut soak: %s\n", e.what());
    return 5;
  }
  std::printf("\n%s  written to %s: soak.txt, soak.json, processes.csv, rss.png, cpu.png\n",
              analysis::soak_text(r).c_str(), o.dir.c_str());
  if (r.interrupted) return 130;
  return r.passed() ? 0 : 1;
}

}  // namespace taut::cli

// taut sim MISSION.yaml: the mission in one process, no DDS, deterministic for a seed.
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "commands.hpp"
#include "common/summaries/run_analysis.hpp"
#include "common/summaries/run_plots.hpp"
#include "common/util/data_path.hpp"
#include "tool_support.hpp"
#include "tools/harness/batch.hpp"
#include "tools/harness/mission_setup.hpp"
#include "tools/harness/simulation.hpp"

namespace taut::cli {

namespace {

util::Args sim_options() {
  util::Args a;
  a.positional("MISSION", "mission file, e.g. deploy/missions/fig6a.yaml (not with --batch)", false)
      .integer("batch", "N",
               "fly N missions drawn at random instead (see --family); 0: one mission", "0", 0,
               100000)
      .option("family", "F",
              "--batch: random (obstacle fields), wall (Fig. 5's long wall), walls (thin "
              "walls and bays) or encounters (a moving vessel: head-on, crossing from starboard "
              "and port, overtaking, overtaken; 45 kinds, --batch 360 for 8 of each)",
              "random")
      .option("noise", "F[,F...]",
              "--batch: fly every mission at each sonar noise level, F x the sonar config's "
              "Rayleigh sigma",
              "1")
      .option("nav-noise", "M[,M...]",
              "--batch: ... and at each navigation noise level, M m per axis, at most 4 (the "
              "modeller's stated position error; the clearance check allows 2 M more)",
              "0")
      .integer("jobs", "J", "--batch: missions in parallel", "1", 1, 64)
      .flag("plots", "--batch: also each mission's summary, scenario and plots in DIR/SEED/")
      .number("clearance", "M",
              "--batch: d_c [m] (0: 10 for random fields, 40 for walls, where "
              "Remark 1's d_c > 2 R_min = 34.4 m matters)",
              "0", 0.0, 500.0)
      .integer("seed", "S",
               "random seed of the sonar noise, the current and the navigation "
               "errors (0: the configs' own)",
               "0", 0, 4294967295L)
      .option("out", "DIR", "run folder (default: runs/MISSION-sim-YYYYmmdd-HHMMSS)")
      .number("timeout", "S", "end after S seconds of sim time (0: the mission's timeout)", "0",
              0.0, 1000000.0)
      .number("hold-s", "S",
              "after the goal is reached, fly on S seconds of sim time holding station, then "
              "judge from the truth whether the vehicle stayed within the goal tolerance "
              "(exit 6 if not; 0: end when the goal is reached; not with --batch)",
              "0", 0.0, 1000000.0)
      .flag("contacts",
            "the vehicle simulator reports the scenario's moving obstacles (contacts.report: as "
            "AIS would, true outline, position and velocity, once a second) to the modeller "
            "and the planner")
      .option("config", "COMPONENT=FILE[,...]",
              "start a component's config from FILE instead of the built-in defaults (the "
              "mission's values still go on top: scenario, start, current, navigation errors, "
              "seeds), e.g. sonar=harsh-sonar.yaml; with --batch too",
              "")
      .flag("no-plots", "do not draw the plots");
  return a;
}

// taut sim --batch N: the batch's options checked, then the batch flown; its exit status.
int sim_batch(const util::Args& a, const harness::ConfigFiles& config_files) {
  if (a.get_double("hold-s") > 0) {
    std::fprintf(stderr, "taut sim: --hold-s: not with --batch (one mission only)\n");
    return 2;
  }
  harness::BatchOptions b;
  b.count = static_cast<int>(a.get_int("batch"));
  b.seed = a.get_int("seed") > 0 ? static_cast<std::uint32_t>(a.get_int("seed")) : 1u;
  b.jobs = static_cast<int>(a.get_int("jobs"));  // 1 to 64: the parser checked
  const std::string family = a.get("family");
  if (family != "random" && family != "wall" && family != "walls" && family != "encounters") {
    std::fprintf(stderr,
                 "taut sim: --family: expected random, wall, walls or encounters, got '%s'\n",
                 family.c_str());
    return 2;
  }
  b.family = family == "wall"         ? harness::BatchFamily::kWall
             : family == "walls"      ? harness::BatchFamily::kWalls
             : family == "encounters" ? harness::BatchFamily::kEncounters
                                      : harness::BatchFamily::kRandom;
  b.contacts = a.has("contacts");
  try {
    b.noise_factors = harness::parse_levels("--noise", a.get("noise"), 0.0, 12.0);
    b.nav_noise_m = harness::parse_levels("--nav-noise", a.get("nav-noise"), 0.0, 4.0);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "taut sim: %s\n", e.what());
    return 2;
  }
  b.clearance_m = a.get_double("clearance");
  b.plots = a.has("plots");
  b.config_files = config_files;
  b.out_dir = a.get("out").empty() ? "runs/batch-" + a.get("family") : a.get("out");
  try {
    return harness::run_batch(b);
  } catch (const std::exception& e) {  // a level's config that does not load
    std::fprintf(stderr, "taut sim: %s\n", e.what());
    return 2;
  }
}

// taut sim MISSION: one mission flown and its outputs written; the exit status.
int sim_one(const util::Args& a, const harness::ConfigFiles& config_files) {
  if (a.positionals().empty()) {
    std::fprintf(stderr, "taut sim: expected a MISSION file (or --batch N)\n");
    return 2;
  }
  for (const char* batch_only : {"noise", "nav-noise"}) {
    if (a.get(batch_only) != (std::string(batch_only) == "noise" ? "1" : "0")) {
      std::fprintf(stderr, "taut sim: --%s sweeps a batch: use it with --batch N\n", batch_only);
      return 2;
    }
  }
  scenario::Mission mission;
  harness::SimOptions o;
  if (!harness::load_mission_or_report("taut sim", a.positionals().at(0), mission)) return 2;
  o.seed = static_cast<std::uint32_t>(a.get_int("seed"));  // in range: the parser checked
  o.timeout_s = a.get_double("timeout");
  o.hold_s = a.get_double("hold-s");
  o.contacts = a.has("contacts");
  if (o.hold_s > 0) mission.params.hold_station = true;  // a hold is judged: fly the approach
  o.config_files = config_files;
  std::string dir = a.get("out");
  if (dir.empty()) dir = "runs/" + mission.params.name + "-sim-" + local_timestamp();
  try {
    std::filesystem::create_directories(dir);
    const harness::SimResult r = simulate(mission, o);
    const auto out = analysis::write_run_outputs(r.data, mission, dir, !a.has("no-plots"));
    std::printf(
        "taut sim: %s: %s in %.1f s of sim time, %.2f s of wall time (%.0fx real time)\n\n%s",
        mission.params.name.c_str(), std::string(to_string(r.outcome)).c_str(), r.sim_s, r.wall_s,
        r.wall_s > 0 ? r.sim_s / r.wall_s : 0.0, out.text.c_str());
    for (const auto& f : out.plots) std::printf("  plot %s\n", f.c_str());
    std::printf("  summary %s/summary.txt, %s/summary.json\n", dir.c_str(), dir.c_str());
    return harness::exit_status(r.outcome);
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "taut sim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut sim: %s\n", e.what());
    return 5;
  }
}

}  // namespace

int sim_mission(const std::vector<std::string>& args) {
  util::Args a = sim_options();
  if (int rc =
          parse_or_exit(a, args, "taut sim MISSION.yaml [options] | taut sim --batch N [options]",
                        "Flies a mission with the five component nodes in this one process, "
                        "no DDS, on one sim clock, as fast as the CPU allows; the same seed "
                        "gives the same flight. Writes summary.json, summary.txt and the map "
                        "and heading plots.\nExit status: 0 goal reached (and held, with "
                        "--hold-s), 3 collision, 4 timeout, 6 left the goal while holding it, "
                        "2 bad input.",
                        false);
      rc >= 0) {
    return rc;
  }
  harness::ConfigFiles config_files;
  try {
    config_files = harness::parse_config_files(a.get("config"));
    harness::check_config_files(config_files);
  } catch (const std::exception& e) {  // std::invalid_argument, config::ConfigError
    std::fprintf(stderr, "taut sim: %s\n", e.what());
    return 2;
  }
  return a.get_int("batch") > 0 ? sim_batch(a, config_files) : sim_one(a, config_files);
}

}  // namespace taut::cli

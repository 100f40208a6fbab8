// taut soak --minutes N: fly missions back to back with `taut run` and total what they saw.
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "commands.hpp"
#include "common/runtime/data_path.hpp"
#include "common/util/json.hpp"
#include "common/util/stats.hpp"
#include "run_analysis.hpp"
#include "tool_support.hpp"

namespace taut::cli {

int soak(const std::vector<std::string>& args) {
  util::Args a;
  a.option("minutes", "N", "wall minutes to keep flying (the last run is cut at the end)", "1")
      .option("mission", "FILE", "mission to fly again and again", "deploy/missions/fig6a.yaml")
      .option("out", "DIR", "soak folder: one run folder per mission, soak.json, soak.txt",
              "runs/soak")
      .flag("keep-recordings", "keep every run's recording.sqlite (about 2 MB per sim second)");
  if (int rc = parse_or_exit(a, args, "taut soak [options]",
                             "Flies a mission back to back with `taut run` for N wall minutes at "
                             "--warp W and reports deadline misses per topic (from Health and "
                             "the recordings, with those during host stalls told apart), data "
                             "age and planner time percentiles over all runs, and outcomes. Exit "
                             "0 when no miss happened outside a host stall and no run failed.");
      rc >= 0) {
    return rc;
  }
  const double minutes = a.get_double("minutes");
  if (!(minutes > 0)) {
    std::fprintf(stderr, "taut soak: --minutes must be > 0\n");
    return 2;
  }
  scenario::Mission mission;
  std::string mission_file;
  try {
    mission_file = runtime::find_data_file(a.get("mission"));
    mission = scenario::load_mission(mission_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut soak: %s\n", e.what());
    return 2;
  }
  const std::string dir = a.get("out");
  std::filesystem::create_directories(dir);
  const double warp = a.get_double("warp");
  using Clock = std::chrono::steady_clock;
  const auto end = Clock::now() + std::chrono::milliseconds(static_cast<long>(minutes * 60000));

  std::map<std::string, TopicMisses> topics;
  std::map<std::string, int> outcomes;
  std::vector<double> ages, plan;
  std::uint64_t misses = 0, unexplained = 0, stalls = 0, safe_holds = 0;
  double worst_stall = 0, sim_s = 0;
  int runs = 0, failed = 0;
  while (Clock::now() < end && !runtime::StopSignal::requested()) {
    const double left_wall = std::chrono::duration<double>(end - Clock::now()).count();
    const std::string run_dir = dir + "/run-" + std::to_string(++runs);
    std::filesystem::remove_all(run_dir);
    std::vector<std::string> run_args{mission_file, "--out", run_dir, "--no-plots", "--timeout",
                                      std::to_string(std::max(1.0, left_wall * warp))};
    for (const char* k : {"domain", "warp", "qos", "participant-profile"}) {
      if (a.has(k)) {
        run_args.push_back(std::string("--") + k);
        run_args.push_back(a.get(k));
      }
    }
    std::printf("== soak run %d (%.1f wall minutes left)\n", runs, left_wall / 60);
    std::fflush(stdout);
    const int rc = run_mission(run_args);
    try {
      const RunData data = load_run(run_dir + "/recording.sqlite");
      const RunSummary s = summarize_run(data, mission);
      ++outcomes[s.outcome];
      // A run cut at the soak's end times out; any other end but the goal is a failure.
      if (rc != 0 && !(rc == 4 && Clock::now() >= end)) ++failed;
      for (const auto& [t, m] : s.topics) topics[t] += m;
      misses += s.deadline_misses_total;
      unexplained += s.deadline_misses_unexplained;
      stalls += s.host_stalls;
      worst_stall = std::max(worst_stall, s.host_stall_worst_s);
      safe_holds += s.safe_hold_entries;
      sim_s += s.travel_time_s;
      const auto a_run = data_ages(data), p_run = planner_times(data);
      ages.insert(ages.end(), a_run.begin(), a_run.end());
      plan.insert(plan.end(), p_run.begin(), p_run.end());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "taut soak: run %d: %s\n", runs, e.what());
      ++failed;
    }
    if (!a.has("keep-recordings")) std::filesystem::remove(run_dir + "/recording.sqlite");
  }
  const auto age = util::summarize(ages);
  const auto pt = util::summarize(plan);

  char b[512];
  std::string text;
  std::snprintf(b, sizeof b,
                "soak: %d runs of %s at warp %g, %.0f s of sim time, %.1f wall minutes\n", runs,
                mission.params.name.c_str(), warp, sim_s, minutes);
  text += b;
  for (const auto& [o, n] : outcomes) {
    std::snprintf(b, sizeof b, "  %-14s %d\n", o.c_str(), n);
    text += b;
  }
  std::snprintf(b, sizeof b,
                "  deadline misses %llu, outside host stalls %llu; host stalls %llu (worst %.1f ms); "
                "SAFE_HOLD entries %llu\n"
                "  data age p50 %.1f ms p99 %.1f ms; planner p50 %.2f ms p99 %.2f ms\n",
                static_cast<unsigned long long>(misses), static_cast<unsigned long long>(unexplained),
                static_cast<unsigned long long>(stalls), worst_stall * 1e3,
                static_cast<unsigned long long>(safe_holds), age.p50 * 1e3, age.p99 * 1e3,
                pt.p50 * 1e3, pt.p99 * 1e3);
  text += b;
  text += topic_table(topics);
  util::JsonWriter w;
  w.begin_object();
  w.key("mission"); w.value(std::string_view(mission.params.name));
  w.key("runs"); w.value(static_cast<std::int64_t>(runs));
  w.key("failed_runs"); w.value(static_cast<std::int64_t>(failed));
  w.key("sim_s"); w.value(sim_s);
  w.key("deadline_misses_total"); w.value(misses);
  w.key("deadline_misses_unexplained"); w.value(unexplained);
  w.key("host_stalls"); w.value(stalls);
  w.key("host_stall_worst_s"); w.value(worst_stall);
  w.key("data_age_p50_s"); w.value(age.p50);
  w.key("data_age_p99_s"); w.value(age.p99);
  w.key("planner_p50_s"); w.value(pt.p50);
  w.key("planner_p99_s"); w.value(pt.p99);
  w.key("topics");
  topics_json(w, topics);
  w.end_object();
  std::ofstream(dir + "/soak.json") << w.str() << "\n";
  std::ofstream(dir + "/soak.txt") << text;
  std::printf("\n%s  written to %s/soak.txt and soak.json\n", text.c_str(), dir.c_str());
  return unexplained == 0 && failed == 0 ? 0 : 1;
}

}  // namespace taut::cli

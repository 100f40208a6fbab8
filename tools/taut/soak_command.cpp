// taut soak --minutes N: one system, launched once, flies a mission there and back for N wall
// minutes; deadline misses, ping age and planner time over every leg, and each process's CPU
// and RSS over time (its growth per hour) from their Health.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "commands.hpp"
#include "common/analysis/run_analysis.hpp"
#include "common/analysis/run_plots.hpp"
#include "common/launch/shm.hpp"
#include "common/util/json.hpp"
#include "common/util/stats.hpp"
#include "tool_support.hpp"
#include "tools/harness/live_system.hpp"
#include "tools/harness/mission_setup.hpp"
#include "tools/harness/process_usage.hpp"

namespace taut::cli {

namespace {
struct Leg {
  int number = 0;
  bool reversed = false;
  std::string dir;
  LegResult result;
  double end_wall_s = 0;  // [s, wall] since the soak started
  double end_t_s = 0;     // [s, wall] since the components came up (the usage samples' time)
};

// The totals over the legs summarized so far.
struct Totals {
  std::map<std::string, TopicMisses> topics;
  std::map<std::string, int> outcomes;
  std::vector<double> ages, plan;
  std::uint64_t misses = 0, deadline_samples = 0, lost = 0, stalls = 0, safe_holds = 0;
  double worst_stall = 0, sim_s = 0;
  std::map<int, WakeupHistogram> wakeups;  // per CPU, over the legs
  int failed = 0;

  // Summarizes a finished leg from its recording into leg.dir (then deletes the recording
  // unless `keep`) and adds it up. `cut`: the soak's end stopped it, which is no failure.
  void add(const Leg& leg, bool cut, const scenario::Mission& mission, bool plots, bool keep) {
    if (leg.result.outcome != Outcome::kGoalReached && !cut) ++failed;
    ++outcomes[cut ? "cut_at_end" : std::string(to_string(leg.result.outcome))];
    try {
      const RunData data = load_run(leg.dir + "/recording.sqlite");
      const auto out =
          write_run_outputs(data, leg.reversed ? return_leg(mission) : mission, leg.dir, plots);
      const RunSummary& s = out.summary;
      for (const auto& [t, tm] : s.topics) topics[t] += tm;
      misses += s.deadline_misses_total;
      deadline_samples += s.deadline_samples;
      lost += s.samples_lost;
      stalls += s.host_stalls;
      for (const auto& h : s.host_wakeups) {
        auto& t = wakeups[h.cpu];
        t.cpu = h.cpu;
        t.wakeups += h.wakeups;
        for (std::size_t i = 0; i < h.late.size(); ++i) t.late[i] += h.late[i];
        t.worst_s = std::max(t.worst_s, h.worst_s);
      }
      worst_stall = std::max(worst_stall, s.host_stall_worst_s);
      safe_holds += s.safe_hold_entries;
      sim_s += s.travel_time_s;
      const auto a_leg = ping_ages(data), p_leg = planner_times(data);
      ages.insert(ages.end(), a_leg.begin(), a_leg.end());
      plan.insert(plan.end(), p_leg.begin(), p_leg.end());
      std::printf(
          "  leg %d: %s, %.1f s sim, deadline misses %llu (%.1f per 10,000 samples), %llu samples "
          "missing\n",
          leg.number, std::string(to_string(leg.result.outcome)).c_str(), s.travel_time_s,
          static_cast<unsigned long long>(s.deadline_misses_total), s.misses_per_10k,
          static_cast<unsigned long long>(s.samples_lost));
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "taut soak: leg %d: %s\n", leg.number, e.what());
      ++failed;
    }
    if (!keep) std::filesystem::remove(leg.dir + "/recording.sqlite");
  }
};

// What a soak writes into its folder (and a new soak removes first; nothing else is touched).
void remove_soak_outputs(const std::string& dir) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    const bool ours = n.rfind("leg-", 0) == 0 || n == "config" || n == "logs" ||
                      n == "system.yaml" || n == "processes.csv" || n.rfind("soak.", 0) == 0 ||
                      n.rfind("rss.", 0) == 0 || n.rfind("cpu.", 0) == 0;
    if (ours) fs::remove_all(e.path());
  }
}
}  // namespace

int soak(const std::vector<std::string>& args) {
  util::Args a;
  a.option("minutes", "N", "wall minutes to keep flying (the last leg is cut at the end)", "1")
      .option("mission", "FILE", "mission to fly there and back", "deploy/missions/fig6a.yaml")
      .option("out", "DIR",
              "soak folder: config/, logs/, leg-N/ (summary of each leg), "
              "soak.txt, soak.json, processes.csv, rss and cpu plots",
              "runs/soak")
      .option("seed", "S",
              "random seed of the sonar noise, the current and the navigation "
              "errors (0: the configs' own)",
              "0")
      .option("nice", "N", "niceness of the component processes", "-5")
      .option("rt-priority", "P",
              "1-88: SCHED_FIFO for the component processes as `taut run` "
              "sets it (sonar, modeller P; planner P+5; vehicle, autopilot "
              "P+10); 0: normal scheduling",
              "20")
      .option("start-timeout", "S", "wall seconds to wait for every component's first Health", "30")
      .option("recorder-profile", "NAME",
              "participant profile of the recorder and the goal "
              "writer (default: "
              "taut.participant.udp with the default "
              "--participant-profile, else that profile)",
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
  const double minutes = a.get_double("minutes");
  if (!(minutes > 0)) {
    std::fprintf(stderr, "taut soak: --minutes must be > 0\n");
    return 2;
  }
  scenario::Mission mission;
  if (!load_mission_or_report("taut soak", a.get("mission"), mission)) return 2;
  const auto opts = runtime::runtime_options(a);
  if (!warp_supported("taut soak", opts)) return 2;  // before anything is removed or started
  const double warp = opts.warp;
  const std::string dir = a.get("out");
  remove_soak_outputs(dir);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::milliseconds(static_cast<long>(minutes * 60000));
  auto since_start = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };

  const auto shm_before = launch::fastdds_shm_files();
  std::vector<Leg> legs;
  Totals totals;
  const bool plots = a.has("plots"), keep = a.has("keep-recordings");
  std::vector<UsageSample> usage;
  std::map<std::string, int> restarts;
  std::string failure;
  double stop_ms = 0;
  try {
    auto leg_dir = [&](int n) {
      const std::string d = dir + "/leg-" + std::to_string(n);
      std::filesystem::create_directories(d);
      return d;
    };
    LiveSystem::Options lo;
    lo.dir = dir;
    lo.seed = static_cast<std::uint32_t>(a.get_int("seed"));
    lo.nice = static_cast<int>(a.get_int("nice"));
    lo.rt_priority = static_cast<int>(a.get_int("rt-priority"));
    lo.runner = "soak";
    lo.recorder_profile = recorder_profile(a);
    LiveSystem sys(a, mission, lo, leg_dir(1) + "/recording.sqlite");
    const double sim0 = sys.clock().now();
    sys.on_health([&usage, sim0, warp](const msg::Health& h) {
      UsageSample u;
      if (usage_of(h, (h.header().stamp_s() - sim0) / warp, u)) usage.push_back(std::move(u));
    });
    failure = sys.wait_ready(a.get_double("start-timeout"));
    while (failure.empty() && Clock::now() < end && !runtime::StopSignal::requested()) {
      Leg leg;
      leg.number = static_cast<int>(legs.size()) + 1;
      leg.reversed = leg.number % 2 == 0;
      leg.dir = leg_dir(leg.number);
      if (leg.number > 1) {
        // The last leg's recording is finished: summarize it (and free its disk) while the
        // vehicle holds at its goal, before the next goal.
        sys.record_to(leg.dir + "/recording.sqlite");
        totals.add(legs.back(), false, mission, plots, keep);
      }
      sys.set_meta("leg", std::to_string(leg.number));
      sys.set_meta("reversed", leg.reversed ? "1" : "0");
      const double left_wall = std::chrono::duration<double>(end - Clock::now()).count();
      std::printf("== soak leg %d (%s), %.1f wall minutes left\n", leg.number,
                  leg.reversed ? "goal to start" : "start to goal", left_wall / 60);
      std::fflush(stdout);
      sys.set_label("leg " + std::to_string(leg.number));
      const auto m = leg.reversed ? return_leg(mission) : mission;
      leg.result = sys.fly(m, std::min(mission.params.timeout_s, std::max(1.0, left_wall * warp)));
      leg.end_wall_s = since_start();
      leg.end_t_s = (leg.result.end_sim_s - sim0) / warp;
      legs.push_back(leg);
      const auto& o = leg.result.outcome;
      if (o == Outcome::kCollision || o == Outcome::kFailed || o == Outcome::kInterrupted) break;
    }
    stop_ms = sys.stop();
    for (const auto& p : sys.processes()) restarts[p.name] = p.restarts;
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "taut soak: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut soak: %s\n", e.what());
    return 5;
  }
  launch::clean_fastdds_shm(shm_before);
  const double wall_s = since_start();

  // The last leg (its recording finished when the system stopped), then the totals.
  int total_restarts = 0;
  for (const auto& [name, n] : restarts) total_restarts += n;
  if (!legs.empty()) {
    const Leg& leg = legs.back();
    totals.add(leg, leg.result.outcome == Outcome::kTimeout && leg.end_wall_s >= minutes * 60 - 1,
               mission, plots, keep);
  }
  const auto age = util::summarize(totals.ages);
  const auto pt = util::summarize(totals.plan);
  const double warm_up = legs.size() > 1 ? legs.front().end_t_s : 0;
  const auto procs = summarize_usage(usage, warm_up);

  char b[512];
  std::string text;
  std::snprintf(b, sizeof b,
                "soak: %zu legs of %s there and back at warp %g, %.0f s of sim time, %.1f wall "
                "minutes; one launch, %d restarts%s\n",
                legs.size(), mission.params.name.c_str(), warp, totals.sim_s, wall_s / 60,
                total_restarts, failure.empty() ? "" : ("; " + failure).c_str());
  text += b;
  for (const auto& [o, n] : totals.outcomes) {
    std::snprintf(b, sizeof b, "  %-14s %d\n", o.c_str(), n);
    text += b;
  }
  const Budget budget;
  const double per_10k = totals.deadline_samples ? 1e4 * static_cast<double>(totals.misses) /
                                                       static_cast<double>(totals.deadline_samples)
                                                 : 0.0;
  std::snprintf(
      b, sizeof b,
      "  deadline misses %llu over %llu samples: %.1f per 10,000 (budget %g); data samples missing "
      "from the recordings %llu; SAFE_HOLD entries %llu\n"
      "  ping age p50 %.1f ms p99 %.1f ms; planner p50 %.2f ms p99 %.2f ms\n",
      static_cast<unsigned long long>(totals.misses),
      static_cast<unsigned long long>(totals.deadline_samples), per_10k, budget.misses_per_10k,
      static_cast<unsigned long long>(totals.lost),
      static_cast<unsigned long long>(totals.safe_holds), age.p50 * 1e3, age.p99 * 1e3,
      pt.p50 * 1e3, pt.p99 * 1e3);
  text += b;
  {
    std::vector<WakeupHistogram> hs;
    for (const auto& [cpu, h] : totals.wakeups) hs.push_back(h);
    text += host_profile(hs, totals.stalls, totals.worst_stall);
  }
  text += topic_table(totals.topics);
  text += "  processes (from their Health; RSS growth fitted after the first leg):\n";
  text += usage_table(procs);

  util::JsonWriter w;
  w.begin_object();
  w.key("mission");
  w.value(std::string_view(mission.params.name));
  w.key("warp");
  w.value(warp);
  w.key("wall_s");
  w.value(wall_s);
  w.key("legs");
  w.value(static_cast<std::int64_t>(legs.size()));
  w.key("failed_legs");
  w.value(static_cast<std::int64_t>(totals.failed));
  w.key("restarts");
  w.value(static_cast<std::int64_t>(total_restarts));
  w.object("outcomes", totals.outcomes);
  w.key("sim_s");
  w.value(totals.sim_s);
  w.key("deadline_misses_total");
  w.value(totals.misses);
  w.key("deadline_samples");
  w.value(totals.deadline_samples);
  w.key("misses_per_10k");
  w.value(per_10k);
  w.key("misses_budget_per_10k");
  w.value(budget.misses_per_10k);
  w.key("samples_lost");
  w.value(totals.lost);
  w.key("safe_hold_entries");
  w.value(totals.safe_holds);
  w.key("host_stalls");
  w.value(totals.stalls);
  w.key("host_stall_worst_s");
  w.value(totals.worst_stall);
  w.key("ping_age_p50_s");
  w.value(age.p50);
  w.key("ping_age_p99_s");
  w.value(age.p99);
  w.key("planner_p50_s");
  w.value(pt.p50);
  w.key("planner_p99_s");
  w.value(pt.p99);
  w.key("stop_ms");
  w.value(stop_ms);
  w.key("processes");
  w.begin_object();
  for (const auto& u : procs) {
    w.key(u.component);
    w.begin_object();
    w.key("host");
    w.value(std::string_view(u.host));
    w.key("pid");
    w.value(static_cast<std::int64_t>(u.pid));
    w.key("incarnations");
    w.value(static_cast<std::int64_t>(u.incarnations));
    w.key("samples");
    w.value(static_cast<std::int64_t>(u.samples));
    w.key("span_s");
    w.value(u.span_s);
    w.key("cpu_percent");
    w.value(u.cpu_percent);
    w.key("rss_first_kib");
    w.value(u.rss_first_kib);
    w.key("rss_last_kib");
    w.value(u.rss_last_kib);
    w.key("rss_max_kib");
    w.value(u.rss_max_kib);
    w.key("rss_growth_kib_per_h");
    w.value(u.rss_growth_kib_per_h);
    w.key("fit_from_s");
    w.value(u.fit_from_s);
    w.end_object();
  }
  w.end_object();
  w.key("topics");
  topics_json(w, totals.topics);
  w.end_object();
  try {
    write_usage_csv(usage, dir + "/processes.csv");
    if (!usage.empty()) draw_usage_plots(usage, dir);
    std::ofstream(dir + "/soak.json") << w.str() << "\n";
    std::ofstream(dir + "/soak.txt") << text;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut soak: %s\n", e.what());
    return 5;
  }
  std::printf("\n%s  written to %s: soak.txt, soak.json, processes.csv, rss.png, cpu.png\n",
              text.c_str(), dir.c_str());
  if (runtime::StopSignal::requested()) return 130;
  const bool within =
      per_10k <= budget.misses_per_10k && totals.lost == 0 && totals.safe_holds == 0;
  return failure.empty() && within && totals.failed == 0 && total_restarts == 0 ? 0 : 1;
}

}  // namespace taut::cli

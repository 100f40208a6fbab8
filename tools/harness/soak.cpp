#include "tools/harness/soak.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include "common/launch/shm.hpp"
#include "common/runtime/main.hpp"
#include "common/runtime/signals.hpp"
#include "common/summaries/run_plots.hpp"
#include "tools/harness/live_system.hpp"
#include "tools/harness/mission_setup.hpp"

namespace taut::harness {

namespace {
using analysis::SoakReport;
using Clock = std::chrono::steady_clock;

struct Leg {
  int number = 0;
  bool reversed = false;
  std::string dir;
  LegResult result;
  double end_wall_s = 0;  // [s, wall] since the soak started
  double end_t_s = 0;     // [s, wall] since the components came up (the usage samples' time)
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

// Summarizes a finished leg from its recording into its folder (then deletes the recording
// unless asked to keep it) and adds it to the totals.
void add_leg(SoakReport& r, const Leg& leg, bool cut, const scenario::Mission& mission,
             const SoakOptions& o) {
  const std::string recording = leg.dir + "/recording.sqlite";
  r.totals.count_leg(std::string(to_string(leg.result.outcome)), cut);
  try {
    const analysis::RunData data = analysis::load_run(recording);
    const auto out = analysis::write_run_outputs(data, leg.reversed ? return_leg(mission) : mission,
                                                 leg.dir, o.plots);
    const analysis::RunSummary& s = out.summary;
    r.totals.add(s, analysis::ping_ages(data), analysis::planner_times(data));
    std::printf(
        "  leg %d: %s, %.1f s sim, deadline misses %llu (%.1f per 10,000 samples), %llu samples "
        "missing\n",
        leg.number, std::string(to_string(leg.result.outcome)).c_str(), s.travel_time_s,
        static_cast<unsigned long long>(s.deadline_misses_total), s.misses_per_10k,
        static_cast<unsigned long long>(s.samples_lost));
    std::fflush(stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut soak: leg %d: %s\n", leg.number, e.what());
    r.totals.add_unreadable();
  }
  if (!o.keep_recordings) std::filesystem::remove(recording);
}
}  // namespace

SoakReport soak(const util::Args& a, const scenario::Mission& mission, const SoakOptions& o) {
  SoakReport r;
  r.mission = mission.params.name;
  r.warp = runtime::runtime_options(a).warp;
  remove_soak_outputs(o.dir);
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::milliseconds(static_cast<long>(o.minutes * 60000));
  auto since_start = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  auto leg_dir = [&](int n) {
    const std::string d = o.dir + "/leg-" + std::to_string(n);
    std::filesystem::create_directories(d);
    return d;
  };

  const auto shm_before = launch::fastdds_shm_files();
  std::vector<Leg> legs;
  std::vector<analysis::UsageSample> usage;
  {
    LiveSystem sys(a, mission, o.live, leg_dir(1) + "/recording.sqlite");
    const double sim0 = sys.clock().now(), warp = r.warp;
    sys.on_health([&usage, sim0, warp](const msg::Health& h) {
      analysis::UsageSample u;
      if (analysis::usage_of(h, (h.header().stamp_s() - sim0) / warp, u))
        usage.push_back(std::move(u));
    });
    r.failure = sys.wait_ready(o.start_timeout_s);
    while (r.failure.empty() && Clock::now() < end && !runtime::StopSignal::requested()) {
      Leg leg;
      leg.number = static_cast<int>(legs.size()) + 1;
      leg.reversed = leg.number % 2 == 0;
      leg.dir = leg_dir(leg.number);
      if (leg.number > 1) {
        // The last leg's recording is finished: summarize it (and free its disk) while the
        // vehicle holds at its goal, before the next goal.
        sys.record_to(leg.dir + "/recording.sqlite");
        add_leg(r, legs.back(), false, mission, o);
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
      const auto& out = leg.result.outcome;
      if (out == Outcome::kCollision || out == Outcome::kFailed || out == Outcome::kInterrupted)
        break;
    }
    r.stop_ms = sys.stop();
    for (const auto& p : sys.processes()) r.restarts += p.restarts;
  }
  launch::clean_fastdds_shm(shm_before);
  r.wall_s = since_start();
  r.interrupted = runtime::StopSignal::requested();
  r.legs = legs.size();

  // The last leg: its recording finished when the system stopped.
  if (!legs.empty()) {
    const Leg& leg = legs.back();
    const bool cut =
        leg.result.outcome == Outcome::kTimeout && leg.end_wall_s >= o.minutes * 60 - 1;
    add_leg(r, leg, cut, mission, o);
  }
  const double warm_up = legs.size() > 1 ? legs.front().end_t_s : 0;
  r.processes = analysis::summarize_usage(usage, warm_up);

  analysis::write_usage_csv(usage, o.dir + "/processes.csv");
  if (!usage.empty()) analysis::draw_usage_plots(usage, o.dir);
  write_file(o.dir + "/soak.json", analysis::soak_json(r) + "\n");
  write_file(o.dir + "/soak.txt", analysis::soak_text(r));
  return r;
}

}  // namespace taut::harness

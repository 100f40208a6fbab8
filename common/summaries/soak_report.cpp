#include "common/summaries/soak_report.hpp"

#include <algorithm>
#include <cstdio>

#include "common/util/json.hpp"
#include "common/util/stats.hpp"

namespace taut::analysis {

void SoakTotals::count_leg(const std::string& outcome, bool cut) {
  if (outcome != "goal_reached" && !cut) ++failed;
  ++outcomes[cut ? "cut_at_end" : outcome];
}

void SoakTotals::add(const RunSummary& s, const std::vector<double>& ping_ages,
                     const std::vector<double>& planner_times) {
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
  worst_stall_s = std::max(worst_stall_s, s.host_stall_worst_s);
  safe_holds += s.safe_hold_entries;
  sim_s += s.travel_time_s;
  ping_ages_s.insert(ping_ages_s.end(), ping_ages.begin(), ping_ages.end());
  planner_s.insert(planner_s.end(), planner_times.begin(), planner_times.end());
}

double SoakTotals::misses_per_10k() const {
  return deadline_samples
             ? 1e4 * static_cast<double>(misses) / static_cast<double>(deadline_samples)
             : 0.0;
}

bool SoakReport::passed() const {
  return failure.empty() && !interrupted && totals.failed == 0 && restarts == 0 &&
         totals.misses_per_10k() <= budget.misses_per_10k && totals.lost == 0 &&
         totals.safe_holds == 0;
}

std::string soak_text(const SoakReport& r) {
  const SoakTotals& t = r.totals;
  char b[512];
  std::string text;
  std::snprintf(b, sizeof b,
                "soak: %zu legs of %s there and back at warp %g, %.0f s of sim time, %.1f wall "
                "minutes; one launch, %d restarts%s\n",
                r.legs, r.mission.c_str(), r.warp, t.sim_s, r.wall_s / 60, r.restarts,
                r.failure.empty() ? "" : ("; " + r.failure).c_str());
  text += b;
  for (const auto& [o, n] : t.outcomes) {
    std::snprintf(b, sizeof b, "  %-14s %d\n", o.c_str(), n);
    text += b;
  }
  const auto age = util::summarize(t.ping_ages_s);
  const auto pt = util::summarize(t.planner_s);
  std::snprintf(
      b, sizeof b,
      "  deadline misses %llu over %llu samples: %.1f per 10,000 (budget %g); data samples missing "
      "from the recordings %llu; SAFE_HOLD entries %llu\n"
      "  ping age p50 %.1f ms p99 %.1f ms; planner p50 %.2f ms p99 %.2f ms\n",
      static_cast<unsigned long long>(t.misses),
      static_cast<unsigned long long>(t.deadline_samples), t.misses_per_10k(),
      r.budget.misses_per_10k, static_cast<unsigned long long>(t.lost),
      static_cast<unsigned long long>(t.safe_holds), age.p50 * 1e3, age.p99 * 1e3, pt.p50 * 1e3,
      pt.p99 * 1e3);
  text += b;
  std::vector<WakeupHistogram> hs;
  for (const auto& [cpu, h] : t.wakeups) hs.push_back(h);
  text += host_profile(hs, t.stalls, t.worst_stall_s);
  text += topic_table(t.topics);
  text += "  processes (from their Health; RSS growth fitted after the first leg):\n";
  text += usage_table(r.processes);
  return text;
}

std::string soak_json(const SoakReport& r) {
  const SoakTotals& t = r.totals;
  const auto age = util::summarize(t.ping_ages_s);
  const auto pt = util::summarize(t.planner_s);
  util::JsonWriter w;
  w.begin_object();
  w.field("mission", r.mission);
  w.field("warp", r.warp);
  w.field("wall_s", r.wall_s);
  w.field("legs", static_cast<std::int64_t>(r.legs));
  w.field("failed_legs", static_cast<std::int64_t>(t.failed));
  w.field("restarts", static_cast<std::int64_t>(r.restarts));
  w.object("outcomes", t.outcomes);
  w.field("sim_s", t.sim_s);
  w.field("deadline_misses_total", t.misses);
  w.field("deadline_samples", t.deadline_samples);
  w.field("misses_per_10k", t.misses_per_10k());
  w.field("misses_budget_per_10k", r.budget.misses_per_10k);
  w.field("samples_lost", t.lost);
  w.field("safe_hold_entries", t.safe_holds);
  w.field("host_stalls", t.stalls);
  w.field("host_stall_worst_s", t.worst_stall_s);
  w.field("ping_age_p50_s", age.p50);
  w.field("ping_age_p99_s", age.p99);
  w.field("planner_p50_s", pt.p50);
  w.field("planner_p99_s", pt.p99);
  w.field("stop_ms", r.stop_ms);
  w.field("passed", r.passed());
  w.key("processes");
  w.begin_object();
  for (const auto& u : r.processes) {
    w.key(u.component);
    w.begin_object();
    w.field("host", u.host);
    w.field("pid", static_cast<std::int64_t>(u.pid));
    w.field("incarnations", static_cast<std::int64_t>(u.incarnations));
    w.field("samples", static_cast<std::int64_t>(u.samples));
    w.field("span_s", u.span_s);
    w.field("cpu_percent", u.cpu_percent);
    w.field("rss_first_kib", u.rss_first_kib);
    w.field("rss_last_kib", u.rss_last_kib);
    w.field("rss_max_kib", u.rss_max_kib);
    w.field("rss_growth_kib_per_h", u.rss_growth_kib_per_h);
    w.field("fit_from_s", u.fit_from_s);
    w.end_object();
  }
  w.end_object();
  w.key("topics");
  topics_json(w, t.topics);
  w.end_object();
  return w.str();
}

}  // namespace taut::analysis

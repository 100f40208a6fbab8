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
  w.key("mission");
  w.value(std::string_view(r.mission));
  w.key("warp");
  w.value(r.warp);
  w.key("wall_s");
  w.value(r.wall_s);
  w.key("legs");
  w.value(static_cast<std::int64_t>(r.legs));
  w.key("failed_legs");
  w.value(static_cast<std::int64_t>(t.failed));
  w.key("restarts");
  w.value(static_cast<std::int64_t>(r.restarts));
  w.object("outcomes", t.outcomes);
  w.key("sim_s");
  w.value(t.sim_s);
  w.key("deadline_misses_total");
  w.value(t.misses);
  w.key("deadline_samples");
  w.value(t.deadline_samples);
  w.key("misses_per_10k");
  w.value(t.misses_per_10k());
  w.key("misses_budget_per_10k");
  w.value(r.budget.misses_per_10k);
  w.key("samples_lost");
  w.value(t.lost);
  w.key("safe_hold_entries");
  w.value(t.safe_holds);
  w.key("host_stalls");
  w.value(t.stalls);
  w.key("host_stall_worst_s");
  w.value(t.worst_stall_s);
  w.key("ping_age_p50_s");
  w.value(age.p50);
  w.key("ping_age_p99_s");
  w.value(age.p99);
  w.key("planner_p50_s");
  w.value(pt.p50);
  w.key("planner_p99_s");
  w.value(pt.p99);
  w.key("stop_ms");
  w.value(r.stop_ms);
  w.key("passed");
  w.value(r.passed());
  w.key("processes");
  w.begin_object();
  for (const auto& u : r.processes) {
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
  topics_json(w, t.topics);
  w.end_object();
  return w.str();
}

}  // namespace taut::analysis

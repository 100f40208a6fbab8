#pragma once
// What a soak says: its legs' summaries added up (deadline misses per topic, samples missing,
// SAFE_HOLD entries, ping age and planner time over every leg, the host's stall profile), each
// process's usage over the whole soak, and the verdict; as soak.txt and soak.json.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/summaries/process_usage.hpp"
#include "common/summaries/run_analysis.hpp"

namespace taut::analysis {

struct SoakTotals {
  std::map<std::string, TopicMisses> topics;
  std::map<std::string, int> outcomes;  // legs by outcome ("cut_at_end": stopped by the end)
  std::vector<double> ping_ages_s, planner_s;
  std::uint64_t misses = 0, deadline_samples = 0, lost = 0, stalls = 0, safe_holds = 0;
  double worst_stall_s = 0, sim_s = 0;
  std::map<int, WakeupHistogram> wakeups;  // per CPU, over the legs
  int failed = 0;                          // legs that did not reach their goal, or unreadable

  // A leg that ended with `outcome` (as to_string(Outcome)); `cut`: the soak's end stopped it,
  // which is no failure.
  void count_leg(const std::string& outcome, bool cut);
  // A leg's recording: its summary, ping ages and planner times; a recording that could not
  // be summarized fails its leg.
  void add(const RunSummary& s, const std::vector<double>& ping_ages,
           const std::vector<double>& planner_times);
  void add_unreadable() { ++failed; }
  double misses_per_10k() const;
};

struct SoakReport {
  std::string mission;
  double warp = 1, wall_s = 0, stop_ms = 0;
  std::size_t legs = 0;
  int restarts = 0;     // component restarts over the soak
  std::string failure;  // why the soak stopped early ("" if it ran its time)
  bool interrupted = false;
  SoakTotals totals;
  std::vector<UsageSummary> processes;
  Budget budget;

  // Every leg reached its goal (the last may be cut), misses within the budget, no sample
  // missing, no SAFE_HOLD, no restart, and the soak ran its time.
  bool passed() const;
};

std::string soak_text(const SoakReport& r);  // soak.txt
std::string soak_json(const SoakReport& r);  // soak.json

}  // namespace taut::analysis

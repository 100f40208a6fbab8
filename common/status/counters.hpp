#pragma once
// The event counters components report in Health, by name on the wire (monitors of any build
// read them) and by enum in code (a typo is a compile error, not a counter that stays 0).

#include <cstdint>
#include <optional>
#include <string_view>

namespace taut::runtime {

enum class Counter : std::uint8_t {
  // every component, from its process
  kCpuTimeMs,        // [ms] CPU time used
  kRssKib,           // [KiB] resident set
  kMajorPageFaults,  // pages read back from disk (stalls)
  // vehicle
  kStaleCommands,  // commands older than the fail-safe limit
  kCatchUpClamps,  // integration steps clamped after a stall
  // sonar
  kStalePoseSkips,  // pings skipped for want of a fresh pose
  // modeller
  kFrames,             // sonar frames modelled
  kNoPoseForPing,      // frames without a pose at their ping time
  kFramesOverwritten,  // frames replaced by a newer one before they were modelled
  kRepairedShapes,     // modelled shapes Boost.Geometry called invalid, sent as their hull
  // planner
  kCyclesOverBudget,    // cycles longer than the replanning budget
  kNoPathCycles,        // cycles without a path
  kMapLateCycles,       // cycles planned on a map older than its deadline
  kInvalidMapShapes,    // maps with a C-obstacle the geometry calls invalid (a bow tie, ...)
  kUnsafePathsRefused,  // paths the clearance guard refused (nearer an obstacle than d_c)
  kEvasionCycles,       // cycles evading a moving obstacle: no path kept clear (evade.hpp)
  // planner and modeller
  kContactsRejected,  // Contact samples refused (a NaN, an absurd speed, no extent, ...)
  // autopilot
  kSafeHoldEntries,
  kSafeStopEntries,
  kResumes,           // back to tracking after a safe mode
  kInfeasibleCycles,  // cycles where the current is too strong to hold the course
};

constexpr std::string_view to_string(Counter c) {
  switch (c) {
    case Counter::kCpuTimeMs:
      return "cpu_time_ms";
    case Counter::kRssKib:
      return "rss_kib";
    case Counter::kMajorPageFaults:
      return "major_page_faults";
    case Counter::kStaleCommands:
      return "stale_commands";
    case Counter::kCatchUpClamps:
      return "catch_up_clamps";
    case Counter::kStalePoseSkips:
      return "stale_pose_skips";
    case Counter::kFrames:
      return "frames";
    case Counter::kNoPoseForPing:
      return "no_pose_for_ping";
    case Counter::kFramesOverwritten:
      return "frames_overwritten";
    case Counter::kRepairedShapes:
      return "repaired_shapes";
    case Counter::kCyclesOverBudget:
      return "cycles_over_budget";
    case Counter::kNoPathCycles:
      return "no_path_cycles";
    case Counter::kMapLateCycles:
      return "map_late_cycles";
    case Counter::kInvalidMapShapes:
      return "invalid_map_shapes";
    case Counter::kUnsafePathsRefused:
      return "unsafe_paths_refused";
    case Counter::kEvasionCycles:
      return "evasion_cycles";
    case Counter::kContactsRejected:
      return "contacts_rejected";
    case Counter::kSafeHoldEntries:
      return "safe_hold_entries";
    case Counter::kSafeStopEntries:
      return "safe_stop_entries";
    case Counter::kResumes:
      return "resumes";
    case Counter::kInfeasibleCycles:
      return "infeasible_cycles";
  }
  return "unknown";
}

// A counter of a Health sample (or anything with counters() of name() and value()); none when
// the sample does not carry it.
template <class WithCounters>
std::optional<std::uint64_t> find_counter(const WithCounters& h, Counter k) {
  for (const auto& c : h.counters()) {
    if (c.name() == to_string(k)) return c.value();
  }
  return std::nullopt;
}

}  // namespace taut::runtime

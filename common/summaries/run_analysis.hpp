#pragma once
// What a run folder's recording says: the decoded samples `taut plot` draws and the summary
// `taut run` writes (summary.json and summary.txt). Everything here is computed from the
// recording and the mission, so a summary can be recomputed from a run folder alone.

#include <map>
#include <string>
#include <vector>

#include "common/analysis/chain_latency.hpp"
#include "common/analysis/stall_monitor.hpp"
#include "common/dds/types.hpp"
#include "common/recording/run_db.hpp"
#include "common/scenario/mission.hpp"
#include "common/util/json.hpp"
#include "common/util/stats.hpp"

namespace taut::analysis {

struct PingMark {
  double stamp_s = 0;  // sim time of the ping
};

struct RunData {
  std::map<std::string, std::string> meta;
  std::vector<msg::VehicleState> states;
  std::vector<msg::PlannedPath> paths;
  std::vector<msg::ActuatorCommand> commands;
  std::vector<msg::Health> health;
  std::vector<double> health_rx;           // [s, Unix wall] reception of each Health sample
  std::vector<std::string> health_writer;  // the writer (GUID, hex) of each Health sample
  std::string stall_monitor;   // how the monitor ran ("2 CPUs pinned, SCHED_FIFO 31", ...)
  int stall_monitor_cpus = 0;  // CPUs it watched with a pinned thread each (0: one unpinned)
  std::vector<HostStall> host_stalls;         // seen by the run's monitor threads, merged
  std::vector<WakeupHistogram> host_wakeups;  // per CPU: its monitor thread's late wake-ups
  std::vector<msg::MissionGoal> goals;
  msg::ObstacleMap last_map;  // the newest map (map_version 0 if none)
  std::vector<double> ping_stamps_s;
  std::vector<analysis::Stamped> map_stamps;  // every ObstacleMap's header stamps
  double sonar_range_m = 100, sonar_fov_rad = 1.5708;
  // Per topic, per writer: reception wall times (for gaps) and sequence numbers (for losses).
  struct Stream {
    std::vector<double> reception_s;
    std::vector<std::uint64_t> seq;
  };
  std::map<std::string, std::map<std::string, Stream>> streams;
  std::map<std::string, std::uint64_t> samples_per_topic;
  // Samples whose CDR did not decode into this build's types (a recording by another version).
  std::map<std::string, std::uint64_t> undecodable;
  // Samples that decode but fail validation (dds::validate_sample), left out of the above.
  std::map<std::string, std::uint64_t> invalid;
};

// Reads a run's recording; throws recording::DbError.
RunData load_run(const std::string& db_path);

struct TopicMisses {
  std::uint64_t offered = 0;         // writers' offered-deadline misses (Health)
  std::uint64_t requested = 0;       // readers' requested-deadline misses (Health)
  std::uint64_t reader_lost = 0;     // samples the components' readers lost (Health)
  std::uint64_t recording_gaps = 0;  // reception gaps longer than the deadline in the recording
  double max_gap_s = 0;              // [s, wall] longest reception gap in the mission window
  std::uint64_t seq_gaps = 0;        // samples missing by sequence number in the recording
  std::uint64_t samples = 0;
  std::uint64_t misses() const { return offered + requested; }
  TopicMisses& operator+=(const TopicMisses& o);  // totals over runs (max gap: the largest)
};

// What a run is held to: stated in docs/commands.md and the tests, from measurements on the
// development machine (2 cores, shared). Every deadline miss counts; none is excused.
struct Budget {
  // Offered and requested misses, summed over every endpoint of the topics with a deadline,
  // per 10,000 samples of those topics. 60 s at warp 1 here: 0-1 per run, 20 when the host
  // stalled one CPU for 109 ms (one late sample is a miss for its writer and each reader).
  double misses_per_10k = 50;
};

struct Verdict {
  bool pass = false;
  std::vector<std::string> failures;  // what broke the budget, for people
};

struct RunSummary {
  std::string mission, outcome, reason;
  std::string runner;    // "sim" for taut sim, else taut run
  bool flown = false;    // a MissionGoal went out: there is a flight to judge (not when the
                         // components never started)
  bool complete = true;  // the recording has the run's end (not when the runner was killed)
  double warp = 1;
  double travel_time_s = 0;    // [s, sim] goal published to end (0 when not complete)
  double path_length_m = 0;    // [m] true track length
  double straight_line_m = 0;  // [m] start to goal
  // [m] closest approach of the true position to a true obstacle; +inf with no obstacles
  // (summary.json: null, summary.txt: "no obstacles")
  double min_clearance_m = 0;
  double required_clearance_m = 0;  // d_c minus the navigation tolerance
  bool clearance_ok = false;
  // Each moving obstacle's closest point of approach: the least distance from the true
  // position to its true outline where it was at that instant, and when [s, sim, since the
  // goal], in the scenario's order.
  struct Approach {
    std::string name;
    double cpa_m = 0, at_s = 0;
  };
  std::vector<Approach> moving_cpa;
  double final_distance_m = 0;  // [m] true position to goal at the end
  double nav_error_max_m = 0;
  // The goal is declared reached from the navigation estimate, which may be off the truth by
  // the mission's stated navigation tolerance; the judge then follows the truth.
  double navigation_tolerance_m = 0;  // [m] mission.navigation.tolerance_m
  double goal_hold_m = -1;  // [m] largest true distance from the goal since the true position
                            // first came within its tolerance (station keeping); -1: never
  std::map<std::string, TopicMisses> topics;
  std::uint64_t deadline_misses_total = 0;  // offered + requested over all topics (Health)
  std::uint64_t deadline_samples = 0;       // samples of the topics with a deadline
  double misses_per_10k = 0;                // deadline_misses_total per 10,000 of them
  std::uint64_t samples_lost = 0;           // data topics: missing by seq in the recording
  // Samples the components' Health counts and the recording has none of: a topic components
  // received that the recorder never got, and a component's writer it never saw (each counted
  // once per topic and participant, with its samples). Part of the verdict; 0 for taut sim.
  std::uint64_t samples_unrecorded = 0;
  std::vector<std::string> unrecorded;  // "taut/mission_goal: 1 received by taut-planner, ..."
  double mission_wall_s = 0;            // [s, wall] goal published to end
  std::map<std::string, std::uint64_t> undecodable;  // per topic (RunData::undecodable)
  std::map<std::string, std::uint64_t> invalid;      // per topic (RunData::invalid)
  std::uint64_t host_stalls = 0;  // wake-ups of a monitor thread late by > 20 ms (merged)
  double host_stall_worst_s = 0;
  std::vector<WakeupHistogram> host_wakeups;  // a diagnostic beside the misses, never subtracted
  std::string stall_monitor;                  // how the monitor ran (recording meta)
  Verdict verdict;                            // against the Budget summarize_run was given
  // The chain's reaction after the goal (common/analysis/chain_latency.hpp) [s, wall]: the
  // ping to the first command derived from it, and each hop on the way.
  util::Summary reaction_s, ping_to_map_s, map_to_path_s, path_to_command_s;
  std::uint64_t pings = 0;   // pings after the goal, of which reaction_s.count reached a command
  util::Summary ping_age_s;  // [s, sim] ActuatorCommand stamp - its ping's, while tracking
  util::Summary nav_age_s;   // [s, sim] ActuatorCommand stamp - its VehicleState's
  util::Summary planner_time_s;  // PlannedPath planning_time_s
  std::uint64_t safe_hold_entries = 0, safe_stop_entries = 0, resumes = 0;
  // The true position moved further between two states than the vehicle can (5 m plus 5 m/s
  // over their interval): a restarted simulator starts elsewhere. Each one fails the run.
  std::uint64_t track_jumps = 0;
  double worst_jump_m = 0;
  std::map<std::string, std::uint64_t> restarts;           // per process, from the launcher
  std::map<std::string, std::uint64_t> major_page_faults;  // per component (Health)
  std::uint64_t planner_cycles_over_budget = 0;
  // [% of one core] CPU per process: each component's from its Health (cpu_time_ms over its
  // span: from its last Health before the goal, or its first if it started later, to its
  // last Health, which may be sent while stopping); `taut run` itself (recorder, monitor,
  // watcher) from the goal to the end, from the recording's meta; and their sum.
  std::map<std::string, double> cpu_percent;
  double cpu_percent_total = 0;
};

// A number from the recording's metadata (`fallback` if absent or not a number).
double meta_number(const RunData& d, const std::string& key, double fallback = 0);
// Sonar ping to actuator command [s, sim], for every command sent after the goal while tracking
// a path planned on a map.
std::vector<double> ping_ages(const RunData& d);
// The chain traced by source stamps after the goal [s, sim] (the summary divides by the warp).
analysis::ChainLatency chain_latency(const RunData& d);
// planning_time_s of every path planned after the goal.
std::vector<double> planner_times(const RunData& d);

RunSummary summarize_run(const RunData& data, const scenario::Mission& mission,
                         const Budget& budget = {});
// The per-topic deadline table of summary.txt, and the "topics" object of summary.json.
std::string topic_table(const std::map<std::string, TopicMisses>& topics);
// The host's stall profile, a diagnostic printed beside the misses (cyclictest's histogram).
std::string host_profile(const std::vector<WakeupHistogram>& wakeups, std::uint64_t stalls,
                         double worst_s);
// The summary against a budget: goal reached, clearance kept, misses within the budget, no data
// sample missing, no SAFE_HOLD, no restart.
Verdict judge(const RunSummary& s, const Budget& b);
void topics_json(util::JsonWriter& w, const std::map<std::string, TopicMisses>& topics);
std::string summary_json(const RunSummary& s);
std::string summary_text(const RunSummary& s);

}  // namespace taut::analysis

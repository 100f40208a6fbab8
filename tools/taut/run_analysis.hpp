#pragma once
// What a run folder's recording says: the decoded samples `taut plot` draws and the summary
// `taut run` writes (summary.json and summary.txt). Everything here is computed from the
// recording and the mission, so a summary can be recomputed from a run folder alone.

#include <map>
#include <string>
#include <vector>

#include "common/analysis/chain_latency.hpp"
#include "common/dds/types.hpp"
#include "common/recording/run_db.hpp"
#include "common/scenario/mission.hpp"
#include "common/util/json.hpp"
#include "common/util/stats.hpp"
#include "tools/taut/host_time.hpp"

namespace taut::cli {

struct PingMark {
  double stamp_s = 0;  // sim time of the ping
};

struct RunData {
  std::map<std::string, std::string> meta;
  std::vector<msg::VehicleState> states;
  std::vector<msg::PlannedPath> paths;
  std::vector<msg::ActuatorCommand> commands;
  std::vector<msg::Health> health;
  std::vector<double> health_rx;  // [s, Unix wall] reception of each Health sample
  std::string stall_monitor;  // how the monitor ran ("2 CPUs pinned, SCHED_FIFO 31", ...)
  int stall_monitor_cpus = 0;  // CPUs it watched with a pinned thread each (0: one unpinned)
  std::vector<HostStall> host_stalls;  // seen by the run's monitor threads, merged
  // Every late wake-up of a monitor thread over the holdoff threshold (1 ms), with its CPU:
  // what deadline misses are weighed against (host_time.hpp). Absent from older recordings
  // (threshold 0), and not used when the monitor ran unpinned at normal priority (its own wait
  // for a CPU would count as the host's): the stalls stand in for them then.
  std::vector<HostStall> host_holdoffs;
  double holdoff_threshold_s = 0;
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
};

// Reads a run's recording; throws recording::DbError.
RunData load_run(const std::string& db_path);

struct TopicMisses {
  std::uint64_t offered = 0;     // writers' offered-deadline misses (Health)
  std::uint64_t requested = 0;   // readers' requested-deadline misses (Health)
  std::uint64_t recording_gaps = 0;  // reception gaps longer than the deadline in the recording
  double max_gap_s = 0;          // [s, wall] longest reception gap in the mission window
  std::uint64_t seq_gaps = 0;    // samples missing by sequence number in the recording
  std::uint64_t misses_by_host = 0;  // of offered + requested: late gaps the host's held time explains
  std::uint64_t gaps_by_host = 0;    // of recording_gaps: ... the same for the recorder's gaps
  std::uint64_t samples = 0;
  TopicMisses& operator+=(const TopicMisses& o);  // totals over runs (max gap: the largest)
};

struct RunSummary {
  std::string mission, outcome, reason;
  std::string runner;  // "sim" for taut sim, else taut run
  bool flown = false;   // a MissionGoal went out: there is a flight to judge (not when the
                        // components never started)
  double warp = 1;
  double travel_time_s = 0;     // [s, sim] goal published to end
  double path_length_m = 0;     // [m] true track length
  double straight_line_m = 0;   // [m] start to goal
  double min_clearance_m = 0;   // [m] closest approach of the true position to a true obstacle
  double required_clearance_m = 0;  // d_c minus the navigation tolerance
  bool clearance_ok = false;
  double final_distance_m = 0;  // [m] true position to goal at the end
  double nav_error_max_m = 0;
  std::map<std::string, TopicMisses> topics;
  std::uint64_t deadline_misses_total = 0;  // offered + requested over all topics (Health)
  std::uint64_t deadline_misses_unexplained = 0;  // ... that the host's held time does not explain
  double mission_wall_s = 0;         // [s, wall] goal published to end
  double host_held_s = 0;            // [s, wall] of the mission in which the host held its most-held CPU
  double host_held_fraction = 0;     // ... over the mission's wall time
  double holdoff_threshold_s = 0;    // shortest holdoff counted (0: stalls stood in)
  std::map<std::string, std::uint64_t> undecodable;  // per topic (RunData::undecodable)
  std::uint64_t host_stalls = 0;     // wake-ups of a monitor thread late by > 20 ms (merged)
  std::uint64_t host_stalls_one_cpu = 0;  // ... seen on one CPU only (of several watched)
  double host_stall_worst_s = 0;
  std::string stall_monitor;         // how the monitor ran (recording meta)
  // The chain's reaction after the goal (common/analysis/chain_latency.hpp) [s, wall]: the
  // ping to the first command derived from it, and each hop on the way.
  util::Summary reaction_s, ping_to_map_s, map_to_path_s, path_to_command_s;
  std::uint64_t pings = 0;      // pings after the goal, of which reaction_s.count reached a command
  util::Summary ping_age_s;     // [s, sim] ActuatorCommand stamp - its ping's, while tracking
  util::Summary nav_age_s;      // [s, sim] ActuatorCommand stamp - its VehicleState's
  util::Summary planner_time_s; // PlannedPath planning_time_s
  std::uint64_t safe_hold_entries = 0, safe_stop_entries = 0, resumes = 0;
  std::map<std::string, std::uint64_t> restarts;  // per process, from the launcher
  std::map<std::string, std::uint64_t> major_page_faults;  // per component (Health)
  std::uint64_t planner_cycles_over_budget = 0;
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

RunSummary summarize_run(const RunData& data, const scenario::Mission& mission);
// The per-topic deadline table of summary.txt, and the "topics" object of summary.json.
std::string topic_table(const std::map<std::string, TopicMisses>& topics);
void topics_json(util::JsonWriter& w, const std::map<std::string, TopicMisses>& topics);
std::string summary_json(const RunSummary& s);
std::string summary_text(const RunSummary& s);

}  // namespace taut::cli

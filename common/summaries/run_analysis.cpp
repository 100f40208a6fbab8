#include "common/summaries/run_analysis.hpp"

#include "common/recording/mcap_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "common/config/config.hpp"
#include "common/dds/cdr.hpp"
#include "common/dds/endpoint.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/topics.hpp"
#include "common/geometry/geometry.hpp"
#include "common/scenario/judge.hpp"
#include "common/status/counters.hpp"
#include "common/util/json.hpp"
#include "common/util/text.hpp"

namespace taut::analysis {

namespace {
// Appends the decoded sample if it is valid (the recording keeps what the wire carried, so a
// peer's malformed or invalid samples are in it); counts the others, by topic.
template <class T>
bool decode_into(const recording::Record& r, std::vector<T>& out, RunData& d) {
  T s;
  if (!dds::from_cdr(r.cdr, s)) {
    ++d.undecodable[r.topic];
    return false;
  }
  if (!dds::validate_sample(s).empty()) {
    ++d.invalid[r.topic];
    return false;
  }
  out.push_back(std::move(s));
  return true;
}

using runtime::Counter;
std::uint64_t counter(const msg::Health& h, Counter k) {
  return runtime::find_counter(h, k).value_or(0);
}
}  // namespace

double meta_number(const RunData& d, const std::string& key, double fallback) {
  auto it = d.meta.find(key);
  if (it == d.meta.end() || it->second.empty()) return fallback;
  try {
    return std::stod(it->second);
  } catch (const std::exception&) {
    return fallback;
  }
}

TopicMisses& TopicMisses::operator+=(const TopicMisses& o) {
  offered += o.offered;
  requested += o.requested;
  recording_gaps += o.recording_gaps;
  max_gap_s = std::max(max_gap_s, o.max_gap_s);
  seq_gaps += o.seq_gaps;
  samples += o.samples;
  reader_lost += o.reader_lost;
  return *this;
}

std::vector<double> ping_ages(const RunData& d) {
  const double goal_sim = meta_number(d, "goal_sim_s");
  const std::set<double> pings(d.ping_stamps_s.begin(), d.ping_stamps_s.end());
  std::vector<double> ages;
  for (const auto& c : d.commands) {
    // Steering by a path planned on a map: its source is a ping's stamp.
    if (c.mode() == msg::AutopilotMode::AUTOPILOT_TRACKING && c.header().stamp_s() >= goal_sim &&
        pings.count(c.header().source_stamp_s())) {
      ages.push_back(c.header().stamp_s() - c.header().source_stamp_s());
    }
  }
  return ages;
}

analysis::ChainLatency chain_latency(const RunData& d) {
  const double goal_sim = meta_number(d, "goal_sim_s");
  const double end_sim = meta_number(d, "end_sim_s", std::numeric_limits<double>::infinity());
  // Only what derives from a ping: paths planned on a map, commands sent while tracking.
  std::vector<analysis::Stamped> paths, commands;
  for (const auto& p : d.paths) {
    if (p.map_version() > 0) paths.push_back({p.header().stamp_s(), p.header().source_stamp_s()});
  }
  for (const auto& c : d.commands) {
    if (c.mode() == msg::AutopilotMode::AUTOPILOT_TRACKING) {
      commands.push_back({c.header().stamp_s(), c.header().source_stamp_s()});
    }
  }
  return analysis::trace_chain(d.ping_stamps_s, d.map_stamps, paths, commands, goal_sim, end_sim);
}

std::vector<double> planner_times(const RunData& d) {
  const double goal_sim = meta_number(d, "goal_sim_s");
  std::vector<double> plan;
  for (const auto& p : d.paths) {
    if (p.header().stamp_s() >= goal_sim) plan.push_back(p.planning_time_s());
  }
  return plan;
}

RunData load_run(const std::string& db_path) {
  const auto source = recording::open_recording(db_path);
  const recording::RecordingSource& db = *source;
  RunData d;
  d.meta = db.all_meta();
  std::vector<std::uint8_t> last_map;
  db.for_each(
      "",
      [&](const recording::Record& r) {
        ++d.samples_per_topic[r.topic];
        auto& stream = d.streams[r.topic][r.writer];
        stream.reception_s.push_back(r.reception_s);
        stream.seq.push_back(r.seq);
        if (r.topic == dds::topics::kVehicleState.name) {
          decode_into(r, d.states, d);
        } else if (r.topic == dds::topics::kPlannedPath.name) {
          decode_into(r, d.paths, d);
        } else if (r.topic == dds::topics::kActuatorCommand.name) {
          decode_into(r, d.commands, d);
        } else if (r.topic == dds::topics::kHealth.name) {
          if (decode_into(r, d.health, d)) {
            d.health_rx.push_back(r.reception_s);
            d.health_writer.push_back(r.writer);
          }
        } else if (r.topic == dds::topics::kMissionGoal.name) {
          decode_into(r, d.goals, d);
        } else if (r.topic == dds::topics::kObstacleMap.name) {
          last_map = r.cdr;  // only the newest is drawn
          d.map_stamps.push_back({r.stamp_s, r.source_stamp_s});
        } else if (r.topic == dds::topics::kSonarImage.name) {
          d.ping_stamps_s.push_back(r.source_stamp_s);  // images are large: stamps only
        }
        return true;
      },
      std::string(dds::topics::kSonarImage.name));
  if (!last_map.empty()) dds::from_cdr(last_map, d.last_map);
  if (auto it = d.meta.find("host_stalls"); it != d.meta.end())
    d.host_stalls = parse_stalls(it->second);
  if (auto it = d.meta.find("host_wakeups"); it != d.meta.end())
    d.host_wakeups = parse_histograms(it->second);
  if (auto it = d.meta.find("stall_monitor"); it != d.meta.end()) d.stall_monitor = it->second;
  // The sonar geometry from the first image.
  db.for_each(std::string(dds::topics::kSonarImage.name), [&](const recording::Record& r) {
    msg::SonarImage img;
    if (dds::from_cdr(r.cdr, img)) {
      d.sonar_range_m = img.range_max_m();
      d.sonar_fov_rad = img.fov_horizontal_rad();
    }
    return false;
  });
  return d;
}

Verdict judge(const RunSummary& s, const Budget& b) {
  Verdict v;
  auto fail = [&](std::string why) { v.failures.push_back(std::move(why)); };
  char buf[160];
  if (s.outcome != "goal_reached") fail("outcome " + s.outcome + ", not goal_reached");
  if (s.flown && !s.clearance_ok) fail("closer to a true obstacle than the required clearance");
  if (s.runner != "sim") {  // one process: no deadlines, nothing to lose
    if (s.misses_per_10k > b.misses_per_10k) {
      std::snprintf(buf, sizeof buf,
                    "%.1f deadline misses per 10,000 samples, over the budget of %g",
                    s.misses_per_10k, b.misses_per_10k);
      fail(buf);
    }
    if (s.samples_lost > 0)
      fail(std::to_string(s.samples_lost) + " data samples missing from the recording");
    for (const auto& u : s.unrecorded) fail("not in the recording: " + u);
  }
  if (s.safe_hold_entries > 0) fail(std::to_string(s.safe_hold_entries) + " SAFE_HOLD entries");
  if (s.track_jumps > 0) {
    std::snprintf(buf, sizeof buf,
                  "the true position jumped %llu times (worst %.1f m between two states): a "
                  "restarted vehicle simulator?",
                  static_cast<unsigned long long>(s.track_jumps), s.worst_jump_m);
    fail(buf);
  }
  for (const auto& [name, n] : s.restarts) {
    // The live view's bridge (taut run --view) is a viewer, not part of the mission: its
    // restarts are listed with the others and never fail the verdict.
    if (n > 0 && name != "bridge") fail(name + " restarted " + std::to_string(n) + " times");
  }
  v.pass = v.failures.empty();
  return v;
}

namespace {
// The mission leg's window, as the runner recorded it.
struct Window {
  double goal_sim = 0, end_sim = 0;    // [s, sim]
  double goal_wall = 0, end_wall = 0;  // [s, wall]
};

// The track from the truth: length, distance to the goal, and the clearance the vehicle judged.
void summarize_track(const RunData& d, const scenario::Mission& mission, const Window& w,
                     RunSummary& s) {
  const double goal_sim = w.goal_sim;
  const double end_sim = w.end_sim;
  const auto& sc = mission.scenario;
  s.straight_line_m = geometry::bg::distance(sc.start, sc.goal);
  // Still obstacles as they are, moving ones where they are at each state's time.
  const auto truth = scenario::TrueObstacles::of(sc);
  const bool any_obstacle = !truth.still.empty() || !truth.moving.empty();
  s.min_clearance_m = std::numeric_limits<double>::infinity();
  s.moving_cpa.clear();
  for (const auto& o : truth.moving)
    s.moving_cpa.push_back({o.name, std::numeric_limits<double>::infinity(), 0.0});
  bool have_prev = false;
  geometry::Point prev;
  double prev_stamp_s = 0;
  // The leg ends when the vehicle judged it did (between two states): the first state at or
  // after that is the one that carried the judgment, and is the last of the track.
  bool past_end = false;
  for (const auto& st : d.states) {
    if (st.header().stamp_s() < goal_sim || past_end) continue;
    past_end = end_sim > 0 && st.header().stamp_s() >= end_sim;
    const geometry::Point p(st.truth().x_m(), st.truth().y_m());
    if (have_prev) {
      const double step = geometry::bg::distance(prev, p);
      if (step > 5.0 + 5.0 * std::abs(st.header().stamp_s() - prev_stamp_s)) {
        ++s.track_jumps;
        s.worst_jump_m = std::max(s.worst_jump_m, step);
      } else {
        s.path_length_m += step;
      }
    }
    prev = p;
    prev_stamp_s = st.header().stamp_s();
    have_prev = true;
    if (!truth.still.empty())
      s.min_clearance_m = std::min(s.min_clearance_m, geometry::distance(p, truth.still));
    for (std::size_t i = 0; i < truth.moving.size(); ++i) {
      const double t = st.header().stamp_s();
      const double dist = geometry::bg::distance(p, truth.moving[i].shape_at(t));
      s.min_clearance_m = std::min(s.min_clearance_m, dist);
      if (dist < s.moving_cpa[i].cpa_m)
        s.moving_cpa[i] = {truth.moving[i].name, dist, t - goal_sim};
    }
    s.nav_error_max_m = std::max(s.nav_error_max_m, st.nav_error_m());
    s.final_distance_m = geometry::bg::distance(p, sc.goal);
  }
  if (!std::isfinite(s.min_clearance_m) && any_obstacle) s.min_clearance_m = 0;  // no states
  // The vehicle judged the truth at every integration step, and carries it latched in every
  // later state: that holds even where the recording lost states.
  for (const auto& st : d.states) {
    const bool in_leg =
        end_sim <= 0 || st.header().stamp_s() <= end_sim + 0.1;  // not the drift after
    if (in_leg && st.goal_stamp_s() == goal_sim && st.min_clearance_m() >= 0)
      s.min_clearance_m = st.min_clearance_m();
    if (in_leg && st.goal_stamp_s() == goal_sim && st.goal_hold_m() >= 0)
      s.goal_hold_m = st.goal_hold_m();
  }
  s.navigation_tolerance_m = mission.params.navigation.tolerance_m;
  s.required_clearance_m = mission.params.clearance_m - mission.params.navigation.tolerance_m;
  s.clearance_ok = s.min_clearance_m >= s.required_clearance_m;
}

void summarize_health(const RunData& d, const Window& w, RunSummary& s) {
  const double goal_wall = w.goal_wall;
  // Health counts from each process's start. What the mission saw is, per process incarnation
  // (component, pid), its last sample less its last sample from before the goal (none when it
  // started during the mission): a process that flew earlier legs of a soak is not counted twice.
  struct Ends {
    const msg::Health* from = nullptr;  // the last before the goal, else the first
    const msg::Health* last = nullptr;
    double from_rx = 0, last_rx = 0;
    bool from_before_goal = false;
  };
  std::map<std::pair<std::string, std::uint32_t>, Ends> span;
  for (std::size_t i = 0; i < d.health.size(); ++i) {
    auto& e = span[{d.health[i].component_name(), d.health[i].pid()}];
    const bool before_goal = d.health_rx[i] <= goal_wall;
    if (before_goal || !e.from) e = {&d.health[i], nullptr, d.health_rx[i], 0, before_goal};
    e.last = &d.health[i];
    e.last_rx = d.health_rx[i];
  }
  std::map<std::string, std::pair<double, double>> cpu;  // per component: CPU s, wall s
  for (const auto& [key, e] : span) {
    const msg::Health* base = e.from_before_goal ? e.from : nullptr;
    const msg::Health* h = e.last;
    const std::uint64_t cpu_from = counter(*e.from, Counter::kCpuTimeMs),
                        cpu_last = counter(*h, Counter::kCpuTimeMs);
    if (e.last_rx > e.from_rx && cpu_last >= cpu_from) {
      auto& [cpu_s, wall_s] = cpu[key.first];
      cpu_s += 1e-3 * static_cast<double>(cpu_last - cpu_from);
      wall_s += e.last_rx - e.from_rx;
    }
    auto grown = [&](Counter name) {
      const std::uint64_t now = counter(*h, name), before = base ? counter(*base, name) : 0;
      return now > before ? now - before : 0;
    };
    for (const auto& t : h->topics()) {
      std::uint64_t before = 0;
      if (base) {
        for (const auto& bt : base->topics()) {
          if (bt.topic() == t.topic() && bt.is_writer() == t.is_writer())
            before = bt.deadline_misses();
        }
      }
      auto& tm = s.topics[t.topic()];
      (t.is_writer() ? tm.offered : tm.requested) +=
          t.deadline_misses() - std::min(before, t.deadline_misses());
      std::uint64_t lost_before = 0;
      if (base && !t.is_writer()) {
        for (const auto& bt : base->topics()) {
          if (bt.topic() == t.topic() && !bt.is_writer()) lost_before = bt.lost();
        }
      }
      if (!t.is_writer()) tm.reader_lost += t.lost() - std::min(lost_before, t.lost());
    }
    s.safe_hold_entries += grown(Counter::kSafeHoldEntries);  // the autopilot's
    s.safe_stop_entries += grown(Counter::kSafeStopEntries);
    s.resumes += grown(Counter::kResumes);
    s.planner_cycles_over_budget += grown(Counter::kCyclesOverBudget);  // the planner's
    s.major_page_faults[key.first] += grown(Counter::kMajorPageFaults);
  }
  // taut sim runs every node in one process: its Health counters are that process's.
  if (s.runner == "sim") cpu.clear();
  for (const auto& [name, c] : cpu) s.cpu_percent[name] = 100 * c.first / c.second;
  if (const double harness_s =
          meta_number(d, "harness_cpu_end_s") - meta_number(d, "harness_cpu_goal_s");
      d.meta.count("harness_cpu_goal_s") && d.meta.count("harness_cpu_end_s") &&
      s.mission_wall_s > 0) {
    s.cpu_percent["taut " + s.runner] = 100 * harness_s / s.mission_wall_s;
  }
  for (const auto& [name, pct] : s.cpu_percent) s.cpu_percent_total += pct;
}

// What the components' Health says went over the domain while this recording was open and
// the recording has nothing of. A writer is known by its participant: the first 12 bytes of
// its GUID (24 hex digits) are the participant's, which also wrote the component's Health.
// Counted from each participant's first Health in the file to its newest (the counts run from
// process start; a soak leg's file starts with the previous leg's newest Health).
void summarize_unrecorded(const RunData& d, RunSummary& s) {
  if (s.runner == "sim" || d.health.size() != d.health_writer.size()) return;
  constexpr std::size_t kPrefix = 24;
  for (const auto& w : d.health_writer) {
    if (w.size() < kPrefix) return;  // a recording without writers' GUIDs (e.g. another tool's)
  }
  std::map<std::string, std::set<std::string>> recorded;  // topic -> participants it came from
  for (const auto& [topic, writers] : d.streams) {
    for (const auto& [writer, st] : writers) recorded[topic].insert(writer.substr(0, kPrefix));
  }
  std::map<std::string, std::pair<const msg::Health*, const msg::Health*>> span;  // first, newest
  for (std::size_t i = 0; i < d.health.size(); ++i) {
    auto& [first, newest] = span[d.health_writer[i].substr(0, kPrefix)];
    if (!first) first = &d.health[i];
    newest = &d.health[i];
  }
  auto samples_in = [](const msg::Health& h, const msg::TopicHealth& like) -> std::uint64_t {
    for (const auto& t : h.topics())
      if (t.topic() == like.topic() && t.is_writer() == like.is_writer()) return t.samples();
    return 0;
  };
  std::map<std::string, std::pair<std::uint64_t, std::string>> received;  // topic -> most, by
  for (const auto& [participant, h] : span) {
    for (const auto& t : h.second->topics()) {
      const std::uint64_t before = samples_in(*h.first, t);
      const std::uint64_t n = t.samples() > before ? t.samples() - before : 0;
      if (n == 0 || !dds::find_topic(t.topic())) continue;
      if (t.is_writer()) {
        if (recorded[t.topic()].count(participant)) continue;
        s.samples_unrecorded += n;
        s.unrecorded.push_back(t.topic() + ": " + std::to_string(n) + " written by " +
                               h.second->component_name() +
                               ", whose writer the recording never saw");
      } else if (auto& r = received[t.topic()]; n > r.first) {
        r = {n, h.second->component_name()};
      }
    }
  }
  for (const auto& [topic, r] : received) {
    if (!recorded[topic].empty()) continue;
    s.samples_unrecorded += r.first;
    s.unrecorded.push_back(topic + ": " + std::to_string(r.first) + " received by " + r.second +
                           ", none recorded");
  }
}

void summarize_recording(const RunData& d, const Window& w, RunSummary& s) {
  const double goal_wall = w.goal_wall;
  const double end_wall = w.end_wall;
  // The recording: reception gaps longer than the deadline within the mission window. The
  // deadline is the one the endpoints ran with (Health's deadline_s, warp applied, the
  // longest any endpoint of the topic reported), not recomputed from the topic's rate.
  std::map<std::string, double> deadline_s;
  for (const auto& h : d.health) {
    for (const auto& t : h.topics()) {
      deadline_s[t.topic()] = std::max(deadline_s[t.topic()], static_cast<double>(t.deadline_s()));
    }
  }
  for (const auto& [topic, writers] : d.streams) {
    auto& tm = s.topics[topic];
    tm.samples = d.samples_per_topic.at(topic);
    const auto* spec = dds::find_topic(topic);
    if (!spec || spec->nominal_rate_hz <= 0) continue;
    const auto known = deadline_s.find(topic);
    if (known == deadline_s.end() || known->second <= 0) continue;  // no endpoint had one
    const double deadline_wall = known->second;
    for (const auto& [writer, st] : writers) {
      for (std::size_t i = 1; i < st.reception_s.size(); ++i) {
        if (st.seq[i] > st.seq[i - 1] + 1) tm.seq_gaps += st.seq[i] - st.seq[i - 1] - 1;
        if (st.reception_s[i - 1] < goal_wall || st.reception_s[i] > end_wall) continue;
        const double gap = st.reception_s[i] - st.reception_s[i - 1];
        tm.max_gap_s = std::max(tm.max_gap_s, gap);
        if (gap > deadline_wall) ++tm.recording_gaps;
      }
    }
  }
  for (const auto& [t, tm] : s.topics) {
    s.deadline_misses_total += tm.misses();
    const auto* spec = dds::find_topic(t);
    if (spec && spec->nominal_rate_hz > 0) {  // the data topics, each with a deadline
      s.deadline_samples += tm.samples;
      s.samples_lost += tm.seq_gaps;
    }
  }
  s.misses_per_10k = s.deadline_samples ? 1e4 * static_cast<double>(s.deadline_misses_total) /
                                              static_cast<double>(s.deadline_samples)
                                        : 0;
}

// Latencies of the chain (wall) and ages of the data behind the commands (sim).
void summarize_latencies(const RunData& d, const Window& w, RunSummary& s) {
  const double goal_sim = w.goal_sim;
  {
    const analysis::ChainLatency chain = chain_latency(d);
    auto wall = [&](std::vector<double> v) {
      for (double& x : v) x /= s.warp;
      return util::summarize(v);
    };
    s.reaction_s = wall(chain.reaction_s);
    s.ping_to_map_s = wall(chain.ping_to_map_s);
    s.map_to_path_s = wall(chain.map_to_path_s);
    s.path_to_command_s = wall(chain.path_to_command_s);
    s.pings = chain.pings;
  }
  s.ping_age_s = util::summarize(ping_ages(d));
  {
    std::vector<double> nav;
    for (const auto& c : d.commands) {
      if (c.header().stamp_s() >= goal_sim)
        nav.push_back(c.header().stamp_s() - c.header().nav_stamp_s());
    }
    s.nav_age_s = util::summarize(nav);
  }
  s.planner_time_s = util::summarize(planner_times(d));
}

}  // namespace

RunSummary summarize_run(const RunData& d, const scenario::Mission& mission, const Budget& budget) {
  RunSummary s;
  auto get = [&](const std::string& k) {
    auto it = d.meta.find(k);
    return it == d.meta.end() ? std::string() : it->second;
  };
  s.mission = mission.params.name;
  s.outcome = get("outcome");
  s.reason = get("reason");
  s.runner = get("runner");
  s.warp = meta_number(d, "warp", 1);
  s.flown = d.meta.count("goal_sim_s") > 0;
  const Window w{meta_number(d, "goal_sim_s"), meta_number(d, "end_sim_s"),
                 meta_number(d, "goal_wall_s"), meta_number(d, "end_wall_s")};
  // A runner killed mid-flight leaves no end: nothing is computed from the missing end.
  s.complete = !s.outcome.empty() && (!s.flown || d.meta.count("end_sim_s") > 0);
  if (!s.complete) {
    s.outcome = "incomplete";
    s.reason = "the recording has no end: its runner stopped before the run ended";
  }
  s.travel_time_s = s.complete && s.flown ? w.end_sim - w.goal_sim : 0;
  summarize_track(d, mission, w, s);
  s.undecodable = d.undecodable;
  s.invalid = d.invalid;
  s.mission_wall_s = std::max(0.0, w.end_wall - w.goal_wall);
  s.host_stalls = d.host_stalls.size();
  s.stall_monitor = d.stall_monitor;
  s.host_wakeups = d.host_wakeups;
  for (const auto& st : d.host_stalls)
    s.host_stall_worst_s = std::max(s.host_stall_worst_s, st.duration_s);

  summarize_health(d, w, s);
  summarize_recording(d, w, s);
  summarize_unrecorded(d, s);
  summarize_latencies(d, w, s);
  for (const auto& [k, v] : d.meta) {
    if (k.rfind("restarts.", 0) == 0) s.restarts[k.substr(9)] = std::stoull(v);
  }
  s.verdict = judge(s, budget);
  return s;
}

namespace {

// `name`: {count, p50, p99, max}.
void summary_field(util::JsonWriter& w, const char* name, const util::Summary& u) {
  w.key(name);
  w.begin_object();
  w.field("count", static_cast<std::uint64_t>(u.count));
  w.field("p50", u.p50);
  w.field("p99", u.p99);
  w.field("max", u.max);
  w.end_object();
}

// Per CPU the stall monitor watched: its wake-ups and how late they were, by bucket.
void host_wakeups_json(util::JsonWriter& w, const std::vector<WakeupHistogram>& host_wakeups) {
  w.begin_array();
  for (const auto& h : host_wakeups) {
    w.begin_object();
    w.field("cpu", static_cast<std::int64_t>(h.cpu));
    w.field("wakeups", h.wakeups);
    w.key("late_ms_upper");
    w.begin_array();
    for (const double u : WakeupHistogram::kUpperMs) w.value(u);
    w.end_array();
    w.key("late");
    w.begin_array();
    for (const auto n : h.late) w.value(n);
    w.end_array();
    w.field("worst_s", h.worst_s);
    w.end_object();
  }
  w.end_array();
}

}  // namespace

std::string summary_json(const RunSummary& s) {
  util::JsonWriter w;
  w.begin_object();
  w.field("mission", s.mission);
  w.field("runner", s.runner);
  w.field("outcome", s.outcome);
  w.field("reason", s.reason);
  w.field("warp", s.warp);
  w.field("flown", s.flown);
  w.field("complete", s.complete);
  if (s.flown) {  // a run that never began has no travel time and no clearance
    if (s.complete) {
      w.field("travel_time_s", s.travel_time_s);
    }
    w.field("path_length_m", s.path_length_m);
    w.field("straight_line_m", s.straight_line_m);
    w.field("final_distance_m", s.final_distance_m);
    w.field("min_clearance_m", s.min_clearance_m);
    w.field("required_clearance_m", s.required_clearance_m);
    w.field("clearance_ok", s.clearance_ok);
    w.key("moving_obstacles");
    w.begin_array();
    for (const auto& a : s.moving_cpa) {
      w.begin_object();
      w.field("name", a.name);
      w.field("cpa_m", a.cpa_m);
      w.field("at_s", a.at_s);
      w.end_object();
    }
    w.end_array();
    w.field("nav_error_max_m", s.nav_error_max_m);
    w.field("navigation_tolerance_m", s.navigation_tolerance_m);
    if (s.goal_hold_m >= 0) {
      w.field("goal_hold_m", s.goal_hold_m);
    }
  }
  w.field("deadline_misses_total", s.deadline_misses_total);
  w.field("deadline_samples", s.deadline_samples);
  w.field("misses_per_10k", s.misses_per_10k);
  w.field("samples_lost", s.samples_lost);
  w.field("samples_unrecorded", s.samples_unrecorded);
  w.key("verdict");
  w.begin_object();
  w.field("pass", s.verdict.pass);
  w.key("failures");
  w.begin_array();
  for (const auto& f : s.verdict.failures) w.value(std::string_view(f));
  w.end_array();
  w.end_object();
  w.field("host_stalls", s.host_stalls);
  w.field("host_stall_worst_s", s.host_stall_worst_s);
  w.key("host_wakeups");
  host_wakeups_json(w, s.host_wakeups);
  w.field("stall_monitor", s.stall_monitor);
  w.object("undecodable_samples", s.undecodable);
  w.object("invalid_samples", s.invalid);
  w.key("topics");
  topics_json(w, s.topics);
  w.field("pings", s.pings);
  summary_field(w, "reaction_s", s.reaction_s);
  w.key("hops_s");
  w.begin_object();
  summary_field(w, "ping_to_map", s.ping_to_map_s);
  summary_field(w, "map_to_path", s.map_to_path_s);
  summary_field(w, "path_to_command", s.path_to_command_s);
  w.end_object();
  summary_field(w, "ping_age_s", s.ping_age_s);
  summary_field(w, "nav_age_s", s.nav_age_s);
  summary_field(w, "planner_time_s", s.planner_time_s);
  w.field("planner_cycles_over_budget", s.planner_cycles_over_budget);
  w.key("autopilot");
  w.begin_object();
  w.field("safe_hold_entries", s.safe_hold_entries);
  w.field("safe_stop_entries", s.safe_stop_entries);
  w.field("resumes", s.resumes);
  w.end_object();
  w.field("track_jumps", s.track_jumps);
  w.field("worst_jump_m", s.worst_jump_m);
  w.object("cpu_percent", s.cpu_percent);
  w.field("cpu_percent_total", s.cpu_percent_total);
  w.object("major_page_faults", s.major_page_faults);
  w.object("restarts", s.restarts);
  w.end_object();
  return w.str() + "\n";
}

namespace {

// Travel time, path, clearance and the goal hold.
void flight_text(const RunSummary& s, std::ostringstream& o) {
  char b[512];
  const std::string how =
      s.runner == "sim" ? std::string("taut sim") : "warp " + config::format_number(s.warp);
  if (s.complete) {
    std::snprintf(b, sizeof b,
                  "  travel time %.1f s (sim time, %s), path %.1f m (straight line %.1f m), final "
                  "distance to goal %.1f m\n",
                  s.travel_time_s, how.c_str(), s.path_length_m, s.straight_line_m,
                  s.final_distance_m);
  } else {
    std::snprintf(b, sizeof b,
                  "  incomplete recording: no travel time; path so far %.1f m (straight line "
                  "%.1f m), last distance to goal %.1f m\n",
                  s.path_length_m, s.straight_line_m, s.final_distance_m);
  }
  o << b;
  if (std::isfinite(s.min_clearance_m)) {
    std::snprintf(b, sizeof b,
                  "  minimum clearance %.2f m to the true obstacles (required %.2f m: %s); "
                  "navigation error max %.2f m\n",
                  s.min_clearance_m, s.required_clearance_m, s.clearance_ok ? "ok" : "VIOLATED",
                  s.nav_error_max_m);
  } else {
    std::snprintf(b, sizeof b,
                  "  minimum clearance: no obstacles (required %.2f m); navigation error max "
                  "%.2f m\n",
                  s.required_clearance_m, s.nav_error_max_m);
  }
  o << b;
  for (const auto& a : s.moving_cpa) {
    if (!std::isfinite(a.cpa_m)) continue;
    std::snprintf(b, sizeof b, "  moving obstacle %s: closest approach %.2f m at %.1f s\n",
                  a.name.substr(0, 64).c_str(), a.cpa_m, a.at_s);
    o << b;
  }
  if (s.goal_hold_m >= 0) {
    std::snprintf(b, sizeof b,
                  "  goal: the planner declares it reached by the navigation estimate (stated "
                  "navigation tolerance %.2f m); from the truth, the vehicle stayed within %.2f m "
                  "of the goal after first reaching it\n",
                  s.navigation_tolerance_m, s.goal_hold_m);
    o << b;
  }
}

// The chain's reaction and its hops (not in taut sim: one clock), the age of each command's
// data, the planner's time and the autopilot's safe modes.
void timing_text(const RunSummary& s, std::ostringstream& o) {
  char b[512];
  if (s.runner != "sim") {  // one clock: every hop takes no time
    std::snprintf(b, sizeof b,
                  "  reaction (sonar ping to the first actuator command steering by it, wall time) "
                  "p50 %.2f ms, "
                  "p99 %.2f ms, max %.2f ms, %zu of %llu pings\n"
                  "    hops p50/p99: ping to map %.2f/%.2f ms, map to path %.2f/%.2f ms, path to "
                  "command %.2f/%.2f ms\n",
                  s.reaction_s.p50 * 1e3, s.reaction_s.p99 * 1e3, s.reaction_s.max * 1e3,
                  s.reaction_s.count, static_cast<unsigned long long>(s.pings),
                  s.ping_to_map_s.p50 * 1e3, s.ping_to_map_s.p99 * 1e3, s.map_to_path_s.p50 * 1e3,
                  s.map_to_path_s.p99 * 1e3, s.path_to_command_s.p50 * 1e3,
                  s.path_to_command_s.p99 * 1e3);
    o << b;
  }
  std::snprintf(
      b, sizeof b,
      "  age of each actuator command's data (sim time): ping p50 %.1f ms, p99 %.1f ms; navigation "
      "p50 %.1f ms, p99 %.1f ms\n"
      "  planner p50 %.2f ms, p99 %.2f ms, %llu cycles over budget\n",
      s.ping_age_s.p50 * 1e3, s.ping_age_s.p99 * 1e3, s.nav_age_s.p50 * 1e3, s.nav_age_s.p99 * 1e3,
      s.planner_time_s.p50 * 1e3, s.planner_time_s.p99 * 1e3,
      static_cast<unsigned long long>(s.planner_cycles_over_budget));
  o << b;
  std::snprintf(b, sizeof b, "  autopilot: %llu SAFE_HOLD, %llu SAFE_STOP entries, %llu resumes\n",
                static_cast<unsigned long long>(s.safe_hold_entries),
                static_cast<unsigned long long>(s.safe_stop_entries),
                static_cast<unsigned long long>(s.resumes));
  o << b;
}

// What only a run over DDS has: deadline misses, the host's stalls, samples that did not
// decode or validate, the topics, CPU and page faults.
void dds_text(const RunSummary& s, std::ostringstream& o) {
  char b[512];
  std::snprintf(
      b, sizeof b,
      "  deadline misses: %llu over %llu samples of the topics with a deadline (Health, every "
      "endpoint, none excused): %.1f per 10,000; data samples missing from the recording: %llu\n",
      static_cast<unsigned long long>(s.deadline_misses_total),
      static_cast<unsigned long long>(s.deadline_samples), s.misses_per_10k,
      static_cast<unsigned long long>(s.samples_lost + s.samples_unrecorded));
  o << b;
  for (const auto& u : s.unrecorded) o << "  not in the recording: " << u << "\n";
  o << host_profile(s.host_wakeups, s.host_stalls, s.host_stall_worst_s);
  if (!s.stall_monitor.empty()) o << "  host stall monitor: " << s.stall_monitor << "\n";
  for (const auto& [topic, n] : s.undecodable) {
    std::snprintf(b, sizeof b,
                  "  warning: %llu %s samples do not decode into this build's types (a recording "
                  "by another version of Taut?); what they carry is missing above\n",
                  static_cast<unsigned long long>(n), topic.c_str());
    o << b;
  }
  for (const auto& [topic, n] : s.invalid) {
    std::snprintf(b, sizeof b,
                  "  warning: %llu %s samples were recorded as received but are invalid (a "
                  "non-finite field, an unknown enumerator...); left out above\n",
                  static_cast<unsigned long long>(n), topic.c_str());
    o << b;
  }
  o << topic_table(s.topics);
  if (!s.cpu_percent.empty()) {
    o << "  CPU while flying (% of one core):";
    char pct[32];
    for (const auto& [k, v] : s.cpu_percent) {
      std::snprintf(pct, sizeof pct, " %.1f", v);
      o << " " << k << pct;
    }
    std::snprintf(pct, sizeof pct, "; all %.1f\n", s.cpu_percent_total);
    o << pct;
  }
  if (!s.major_page_faults.empty()) {
    o << "  major page faults (pages read back from disk):";
    for (const auto& [k, v] : s.major_page_faults) o << " " << k << " " << v;
    o << "\n";
  }
}

}  // namespace

std::string summary_text(const RunSummary& s) {
  std::ostringstream o;
  char b[512];
  std::snprintf(b, sizeof b, "mission %s: %s (%s)\n", s.mission.c_str(), s.outcome.c_str(),
                s.reason.c_str());
  o << b;
  auto restarts_line = [&] {
    if (s.restarts.empty()) return;
    o << "  restarts:";
    for (const auto& [k, v] : s.restarts) o << " " << k << " " << v;
    o << "\n";
  };
  if (!s.flown) {
    o << "  the mission was never flown: no travel time, clearance or latency to report\n";
    restarts_line();
    return o.str();
  }
  flight_text(s, o);
  timing_text(s, o);
  if (s.runner != "sim") dds_text(s, o);  // one process, one clock: no DDS, no deadlines
  restarts_line();
  o << "  verdict: " << (s.verdict.pass ? "PASS" : "FAIL");
  for (std::size_t i = 0; i < s.verdict.failures.size(); ++i)
    o << (i ? "; " : ": ") << s.verdict.failures[i];
  o << "\n";
  return o.str();
}

std::string host_profile(const std::vector<WakeupHistogram>& wakeups, std::uint64_t stalls,
                         double worst_s) {
  std::string out;
  char b[256];
  std::snprintf(
      b, sizeof b,
      "  host (a diagnostic, never subtracted): %llu stalls over 20 ms, worst %.1f ms; late "
      "wake-ups of the monitor per CPU (ms: 1-2 2-5 5-10 10-20 20-50 >50):\n",
      static_cast<unsigned long long>(stalls), worst_s * 1e3);
  out += b;
  for (const auto& h : wakeups) {
    std::snprintf(
        b, sizeof b,
        "    cpu %-3s %9llu wake-ups: %6llu %6llu %6llu %6llu %6llu %6llu, worst %.1f ms\n",
        h.cpu < 0 ? "any" : std::to_string(h.cpu).c_str(),
        static_cast<unsigned long long>(h.wakeups), static_cast<unsigned long long>(h.late[0]),
        static_cast<unsigned long long>(h.late[1]), static_cast<unsigned long long>(h.late[2]),
        static_cast<unsigned long long>(h.late[3]), static_cast<unsigned long long>(h.late[4]),
        static_cast<unsigned long long>(h.late[5]), h.worst_s * 1e3);
    out += b;
  }
  return out;
}

void topics_json(util::JsonWriter& w, const std::map<std::string, TopicMisses>& topics) {
  w.begin_object();
  for (const auto& [t, m] : topics) {
    w.key(t);
    w.begin_object();
    w.field("samples", m.samples);
    w.field("offered_deadline_misses", m.offered);
    w.field("requested_deadline_misses", m.requested);
    w.field("recording_gaps_over_deadline", m.recording_gaps);
    w.field("max_reception_gap_s", m.max_gap_s);
    w.field("samples_missing_by_seq", m.seq_gaps);
    w.key("misses_per_10k");
    w.value(m.samples ? 1e4 * static_cast<double>(m.misses()) / static_cast<double>(m.samples)
                      : 0.0);
    w.field("reader_lost", m.reader_lost);
    w.end_object();
  }
  w.end_object();
}

std::string topic_table(const std::map<std::string, TopicMisses>& topics) {
  std::string out;
  char b[256];
  std::snprintf(b, sizeof b, "    %-24s %8s %8s %9s %9s %9s %10s %8s %6s\n", "topic", "samples",
                "offered", "requested", "per 10k", "rec. gaps", "max gap ms", "missing", "lost");
  out += b;
  for (const auto& [t, m] : topics) {
    std::snprintf(
        b, sizeof b, "    %-24s %8llu %8llu %9llu %9.1f %9llu %10.1f %8llu %6llu\n", t.c_str(),
        static_cast<unsigned long long>(m.samples), static_cast<unsigned long long>(m.offered),
        static_cast<unsigned long long>(m.requested),
        m.samples ? 1e4 * static_cast<double>(m.misses()) / static_cast<double>(m.samples) : 0.0,
        static_cast<unsigned long long>(m.recording_gaps), m.max_gap_s * 1e3,
        static_cast<unsigned long long>(m.seq_gaps),
        static_cast<unsigned long long>(m.reader_lost));
    out += b;
  }
  return out;
}

}  // namespace taut::analysis

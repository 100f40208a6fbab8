#include "tools/harness/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "common/config/config.hpp"
#include "common/runtime/component.hpp"
#include "components/autopilot/autopilot_node.hpp"
#include "components/common/polygon_msgs.hpp"
#include "components/modeller/modeller_node.hpp"
#include "components/planner/planner_node.hpp"
#include "components/sonar/sonar_node.hpp"
#include "components/vehicle/vehicle_node.hpp"
#include "tools/harness/mission_setup.hpp"

namespace taut::harness {

namespace {

template <class P>
P mission_params(const char* name, const scenario::Mission& m, const SimOptions& o) {
  return config::load_node<P>(
      mission_config(name, config_base(o.config_files, name, config::example_yaml<P>()), m, o.seed),
      std::string("<taut sim: ") + name + " config>");
}

// --contacts: the vehicle simulator reports the scenario's moving obstacles (contacts.report).
components::VehicleParams vehicle_params(const scenario::Mission& m, const SimOptions& o) {
  auto p = mission_params<components::VehicleParams>("vehicle", m, o);
  if (o.contacts) p.contacts.report = true;
  return p;
}

// Stamps a sample's header as a Writer would.
template <class T>
void stamp(T& sample, std::uint64_t& seq, double now, double ping, double nav) {
  sample.header().seq(++seq);
  sample.header().stamp_s(now);
  sample.header().source_stamp_s(ping);
  sample.header().nav_stamp_s(nav);
}
template <class T>
void stamp(T& sample, std::uint64_t& seq, double now, const components::Provenance& from) {
  stamp(sample, seq, now, from.ping_or(now), from.nav_or(now));
}

msg::Health health_of(const std::string& name, const runtime::Status& st, double now) {
  msg::Health h;
  h.header().stamp_s(now);
  h.header().source_stamp_s(now);
  h.header().nav_stamp_s(now);
  h.component_name("taut-" + name);
  h.state(msg::ComponentState::STATE_FINALIZED);
  runtime::fill_status(h, st, 1.0);  // one clock: sim time is wall time here
  return h;
}

}  // namespace

void check_config_files(const ConfigFiles& files) {
  using namespace components;
  for (const auto& [component, file] : files) {
    if (component == "vehicle") config::load_file<VehicleParams>(file);
    if (component == "sonar") config::load_file<SonarComponentParams>(file);
    if (component == "modeller") config::load_file<ModellerComponentParams>(file);
    if (component == "planner") config::load_file<PlannerComponentParams>(file);
    if (component == "autopilot") config::load_file<AutopilotComponentParams>(file);
  }
}

namespace {

// Counts `map` in r.maps, and in r.invalid_maps if any of its shapes is not a valid polygon
// (shapes unchanged since the last map are not checked again).
class ShapeCheck {
 public:
  void check(const msg::ObstacleMap& map, SimResult& r) {
    ++r.maps;
    std::string why = obstacles_.first_invalid(map.obstacles(), "obstacles");
    const std::string c = c_obstacles_.first_invalid(map.c_obstacles(), "c_obstacles");
    if (why.empty()) why = c;
    if (why.empty()) return;
    if (r.invalid_maps++ == 0)
      r.first_invalid = "map " + std::to_string(map.map_version()) + " " + why;
  }

 private:
  components::ShapeMemo obstacles_, c_obstacles_;
};

}  // namespace

namespace {

std::vector<geometry::Polygon> shapes_of(const scenario::Scenario& sc, bool known_only) {
  std::vector<geometry::Polygon> out;
  for (const auto& ob : sc.obstacles) {
    if (ob.known || !known_only) out.push_back(ob.shape);
  }
  return out;
}

// Takes what an inbox holds, leaving it empty.
template <class T>
T take(T& inbox) {
  return std::exchange(inbox, T{});
}

// A tick by count, so that no time drifts from summing periods.
struct Ticks {
  double period;
  std::uint64_t k = 0;
  double next() const { return static_cast<double>(k) * period; }
};

// The five nodes bound in process (docs/architecture.md). Each node runs through the cycle()
// its component runs, on the same Inputs; what it emits goes at once into the inboxes of the
// nodes that read it (what their DDS readers would hold), and a node takes its inbox at its
// next cycle. The vehicle and the sonar tick at their rates; the modeller cycles on each
// frame, the planner on each map and the autopilot on each state and path, and both at their
// rates once inputs stop (runtime/schedule.hpp), as their components do.
class InProcess {
 public:
  InProcess(const scenario::Mission& m, const SimOptions& o, SimResult& r)
      : vp_(vehicle_params(m, o)),
        sp_(mission_params<components::SonarComponentParams>("sonar", m, o)),
        mp_(mission_params<components::ModellerComponentParams>("modeller", m, o)),
        pp_(mission_params<components::PlannerComponentParams>("planner", m, o)),
        ap_(mission_params<components::AutopilotComponentParams>("autopilot", m, o)),
        vehicle_(vp_, scenario::TrueObstacles::of(m.scenario)),
        sonar_(sp_, m.scenario.still_shapes(), m.scenario.moving_obstacles()),
        modeller_(mp_, shapes_of(m.scenario, true)),
        planner_(pp_),
        autopilot_(ap_),
        r_(r),
        d_(r.data),
        record_pings_(o.record_pings),
        cv_{1.0 / vp_.rate_hz},
        cs_{1.0 / sonar_.ping_rate_hz()},
        tp_(planner_.schedule(), 0.0),
        ta_(autopilot_.schedule(), 0.0) {
    vehicle_.start(vs_, 0.0);
    sonar_.start(ss_);
    modeller_.start(ms_);
    planner_.start(ps_);
    autopilot_.start(as_);
  }

  // The next instant at which a node cycles.
  double next_s() const { return std::min({cv_.next(), cs_.next(), tp_.next_s(), ta_.next_s()}); }

  void send_goal(msg::MissionGoal goal, double now) {
    stamp(goal, seq_goal_, now, now, now);
    goal_to_vehicle_ = goal;
    to_modeller_.goal = goal;
    to_planner_.goal = goal;
    to_autopilot_.goal = goal;
    d_.goals.push_back(std::move(goal));
  }

  // The vehicle's plant step, if due at `now`: the state it published.
  std::optional<msg::VehicleState> vehicle_step(double now) {
    if (cv_.next() > now) return std::nullopt;
    ++cv_.k;
    std::optional<msg::VehicleState> out;
    components::VehicleNode::Inputs in;
    in.goal = take(goal_to_vehicle_);
    vehicle_.cycle(vs_, now, runtime::Wake::kRate, std::move(in),
                   [&](msg::VehicleState& s, const components::Provenance& from) {
                     stamp(s, seq_state_, now, from);
                     to_sonar_.state = s;
                     to_modeller_.states.push_back(s);
                     to_planner_.state = s;
                     to_autopilot_.states.push_back(s);
                     d_.states.push_back(s);
                     out = std::move(s);
                     return now;
                   });
    for (auto& c : vehicle_.contacts_due(now)) {  // as taut-vehicle writes them
      stamp(c, seq_contact_, now, now, now);
      to_modeller_.contacts.push_back(c);
      to_planner_.contacts.push_back(std::move(c));
    }
    return out;
  }

  // The rest of the instant `now`: the sonar's ping and the map and path that follow from it,
  // the planner at its rate, and the autopilot's command, which acts on the vehicle at once.
  void rest_of_instant(double now, bool state_out) {
    path_out_ = false;
    if (cs_.next() <= now) ping(now);
    if (tp_.due(now))
      tp_.ran(now, runtime::Wake::kRate,
              planner_.cycle(ps_, now, runtime::Wake::kRate, take(to_planner_), emit_path(now)));
    const bool took = state_out || path_out_;
    if (!took && !ta_.due(now)) return;
    const runtime::Wake why = ta_.due(now) ? runtime::Wake::kRate : runtime::Wake::kInput;
    autopilot_.cycle(as_, now, why, take(to_autopilot_),
                     [&](msg::ActuatorCommand& c, const components::Provenance& from) {
                       stamp(c, seq_cmd_, now, from);
                       d_.commands.push_back(c);
                       to_vehicle_.command = std::move(c);
                       return now;
                     });
    ta_.ran(now, why, took);
    if (to_vehicle_.command)
      vehicle_.cycle(vs_, now, runtime::Wake::kInput, take(to_vehicle_),
                     [](msg::VehicleState&, const components::Provenance&) { return 0.0; });
  }

  // Each node's Health at the end, and the sonar's fan for the plots.
  void report(double now) {
    const std::pair<const char*, const runtime::Status*> statuses[] = {{"vehicle", &vs_},
                                                                       {"sonar", &ss_},
                                                                       {"modeller", &ms_},
                                                                       {"planner", &ps_},
                                                                       {"autopilot", &as_}};
    for (const auto& [name, st] : statuses) {
      d_.health.push_back(health_of(name, *st, now));
      d_.health_rx.push_back(now);
    }
    d_.sonar_range_m = sp_.sonar.range_max_m;
    d_.sonar_fov_rad = sp_.sonar.fov_horizontal_deg * std::numbers::pi / 180.0;
  }

 private:
  void ping(double now) {
    ++cs_.k;
    sonar_.cycle(ss_, now, take(to_sonar_),
                 [&](msg::SonarImage& img, const components::Provenance& from) {
                   stamp(img, seq_image_, now, from);
                   if (record_pings_) d_.ping_stamps_s.push_back(img.ping_stamp_s());
                   to_modeller_.images.push_back(std::move(img));
                   return now;
                 });
    if (to_modeller_.images.empty()) return;
    modeller_.cycle(ms_, take(to_modeller_),
                    [&](msg::ObstacleMap& map, const components::Provenance& from) {
                      stamp(map, seq_map_, now, from);
                      if (record_pings_) d_.map_stamps.push_back({now, from.ping_or(now)});
                      shapes_.check(map, r_);
                      to_planner_.map = map;
                      d_.last_map = std::move(map);
                      return now;
                    });
    if (to_planner_.map)
      tp_.ran(now, runtime::Wake::kInput,
              planner_.cycle(ps_, now, runtime::Wake::kInput, take(to_planner_), emit_path(now)));
  }

  components::Emit<msg::PlannedPath> emit_path(double now) {
    return [this, now](msg::PlannedPath& path, const components::Provenance& from) {
      stamp(path, seq_path_, now, from);
      to_autopilot_.paths.push_back(path);
      d_.paths.push_back(std::move(path));
      path_out_ = true;
      return now;
    };
  }

  const components::VehicleParams vp_;
  const components::SonarComponentParams sp_;
  const components::ModellerComponentParams mp_;
  const components::PlannerComponentParams pp_;
  const components::AutopilotComponentParams ap_;
  components::VehicleNode vehicle_;
  components::SonarNode sonar_;
  components::ModellerNode modeller_;
  components::PlannerNode planner_;
  components::AutopilotNode autopilot_;
  runtime::Status vs_, ss_, ms_, ps_, as_;
  SimResult& r_;
  analysis::RunData& d_;
  const bool record_pings_;
  Ticks cv_, cs_;
  runtime::CycleTimer tp_, ta_;
  // The inboxes. The vehicle takes a goal only at a plant step, and a command at once.
  components::VehicleNode::Inputs to_vehicle_;
  std::optional<msg::MissionGoal> goal_to_vehicle_;
  components::SonarNode::Inputs to_sonar_;
  components::ModellerNode::Inputs to_modeller_;
  components::PlannerNode::Inputs to_planner_;
  components::AutopilotNode::Inputs to_autopilot_;
  bool path_out_ = false;  // a path went to the autopilot at this instant
  std::uint64_t seq_state_ = 0, seq_image_ = 0, seq_map_ = 0, seq_path_ = 0, seq_cmd_ = 0,
                seq_goal_ = 0, seq_contact_ = 0;
  ShapeCheck shapes_;
};

}  // namespace

SimResult simulate(const scenario::Mission& mission, const SimOptions& o) {
  const auto wall0 = std::chrono::steady_clock::now();
  SimResult r;
  InProcess sim(mission, o, r);
  const msg::MissionGoal goal = mission_goal(mission);
  std::optional<Judged> ended;  // as the vehicle judged the truth
  const double timeout = o.timeout_s > 0 ? o.timeout_s : mission.params.timeout_s;
  bool goal_sent = false;
  double now = 0.0;
  while (true) {
    now = sim.next_s();
    if (!goal_sent && now >= o.goal_at_s) {
      sim.send_goal(goal, now);
      goal_sent = true;
    }
    const auto state = sim.vehicle_step(now);
    if (state && goal_sent) {
      r.hold_m = state->goal_hold_m();
      const double goal_s = r.data.goals.back().header().stamp_s();
      ended = o.hold_s > 0 ? judged_hold(*state, goal_s, mission.params, o.hold_s)
                           : judged(*state, goal_s, mission.params);
      if (ended) break;
    }
    sim.rest_of_instant(now, state.has_value());
    // The timeout bounds the way to the goal; a hold flies on after it.
    const bool holding = o.hold_s > 0 && r.hold_m >= 0;
    if (goal_sent && !holding && now - o.goal_at_s > timeout) break;
  }
  const Judged j = ended ? *ended : timed_out(timeout, now);
  r.outcome = j.outcome;
  r.reason = j.reason;
  if (ended) now = ended->at_s;  // the step it happened at, not the state that carried it
  r.sim_s = now - o.goal_at_s;
  auto& d = r.data;
  d.meta["runner"] = "sim";
  d.meta["seed"] = std::to_string(o.seed);
  d.meta["outcome"] = std::string(to_string(r.outcome));
  d.meta["reason"] = r.reason;
  if (r.hold_m >= 0) d.meta["hold_m"] = config::format_number(r.hold_m);
  if (o.hold_s > 0) d.meta["hold_s"] = config::format_number(o.hold_s);
  d.meta["goal_sim_s"] = config::format_number(o.goal_at_s);
  d.meta["end_sim_s"] = config::format_number(now);
  d.meta["mission_file"] = mission.file;
  d.meta["scenario_file"] = mission.scenario_file;
  sim.report(now);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace taut::harness

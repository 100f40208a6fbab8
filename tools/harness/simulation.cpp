#include "tools/harness/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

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

// Counts `map` in r.maps, and in r.invalid_maps if any of its shapes is not a valid polygon.
// A shape equal to the one at its place in the last map, which passed, is not checked again
// (most maps only add to the known area).
class ShapeCheck {
 public:
  void check(const msg::ObstacleMap& map, SimResult& r) {
    ++r.maps;
    std::string why = first_invalid(map.obstacles(), passed_obstacles_, "obstacles");
    const std::string c = first_invalid(map.c_obstacles(), passed_c_obstacles_, "c_obstacles");
    if (why.empty()) why = c;
    if (why.empty()) return;
    if (r.invalid_maps++ == 0)
      r.first_invalid = "map " + std::to_string(map.map_version()) + " " + why;
  }

 private:
  template <class Items>
  static std::string first_invalid(const Items& items, std::vector<msg::Polygon>& passed,
                                   const char* what) {
    std::string why;
    passed.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
      const msg::Polygon& shape = items[i].shape();
      if (shape == passed[i] && !shape.outer().points().empty()) continue;
      const std::string w = components::invalid_shape(shape);
      passed[i] = w.empty() ? shape : msg::Polygon{};
      if (!w.empty() && why.empty()) why = std::string(what) + "[" + std::to_string(i) + "]: " + w;
    }
    return why;
  }
  std::vector<msg::Polygon> passed_obstacles_, passed_c_obstacles_;  // by place; empty: failed
};

}  // namespace

SimResult simulate(const scenario::Mission& mission, const SimOptions& o) {
  using namespace components;
  const auto wall0 = std::chrono::steady_clock::now();
  const auto& sc = mission.scenario;
  std::vector<geometry::Polygon> world, known;
  for (const auto& ob : sc.obstacles) {
    world.push_back(ob.shape);
    if (ob.known) known.push_back(ob.shape);
  }
  const auto vp = mission_params<VehicleParams>("vehicle", mission, o);
  const auto sp = mission_params<SonarComponentParams>("sonar", mission, o);
  const auto mp = mission_params<ModellerComponentParams>("modeller", mission, o);
  const auto pp = mission_params<PlannerComponentParams>("planner", mission, o);
  const auto ap = mission_params<AutopilotComponentParams>("autopilot", mission, o);
  VehicleNode vehicle(vp, sc.obstacle_union());
  SonarNode sonar(sp, world);
  ModellerNode modeller(mp, known);
  PlannerNode planner(pp);
  AutopilotNode autopilot(ap);
  runtime::Status vs, ss, ms, ps, as;
  vehicle.start(vs, 0.0);
  sonar.start(ss);
  modeller.start(ms);
  planner.start(ps);
  autopilot.start(as);

  msg::MissionGoal goal = mission_goal(mission);

  SimResult r;
  auto& d = r.data;
  ShapeCheck shapes;
  std::optional<Judged> ended;  // as the vehicle judged the truth
  const double timeout = o.timeout_s > 0 ? o.timeout_s : mission.params.timeout_s;
  // The vehicle and the sonar tick by count, so no time drifts from summing periods; the
  // planner and the autopilot run as their components do (runtime/schedule.hpp): on each
  // input, and at their rate once inputs stop. Every sample reaches its readers at once.
  struct Ticks {
    double period;
    std::uint64_t k = 0;
    double next() const { return static_cast<double>(k) * period; }
  };
  Ticks cv{1.0 / vp.rate_hz}, cs{1.0 / sonar.ping_rate_hz()};
  runtime::CycleTimer tp(planner.schedule(), 0.0), ta(autopilot.schedule(), 0.0);
  std::uint64_t seq_state = 0, seq_image = 0, seq_map = 0, seq_path = 0, seq_cmd = 0, seq_goal = 0;
  bool goal_sent = false;
  double now = 0.0;
  // One instant's inputs make one step of each node, as a component's cycle takes every
  // sample that is waiting.
  auto plan = [&](runtime::Wake why, bool fresh_map) {
    Provenance from;
    msg::PlannedPath path = planner.step(ps, now, from);
    stamp(path, seq_path, now, from);
    tp.ran(now, why, fresh_map);
    autopilot.on_path(path, now);
    d.paths.push_back(std::move(path));
  };
  auto command = [&](runtime::Wake why, bool took_input, double path_stamp_s) {
    Provenance from;
    msg::ActuatorCommand cmd = autopilot.step(as, now, from);
    stamp(cmd, seq_cmd, now, from);
    autopilot.published(as, now, from, path_stamp_s);
    ta.ran(now, why, took_input);
    vehicle.on_command(cmd, vs, now);
    d.commands.push_back(cmd);
  };
  while (true) {
    now = std::min({cv.next(), cs.next(), tp.next_s(), ta.next_s()});
    if (!goal_sent && now >= o.goal_at_s) {
      stamp(goal, seq_goal, now, now, now);
      vehicle.on_goal(goal);
      modeller.on_goal(goal);
      planner.on_goal(goal);
      autopilot.on_goal(goal);
      d.goals.push_back(goal);
      goal_sent = true;
    }
    bool state_in = false;
    double path_stamp = -1.0;  // a path went to the autopilot at this instant
    if (cv.next() <= now) {
      ++cv.k;
      msg::VehicleState s = vehicle.step(vs, now);
      stamp(s, seq_state, now, now, now);
      sonar.on_state(s);
      modeller.on_state(s);
      planner.on_state(s);
      autopilot.on_state(s);
      d.states.push_back(s);
      if (goal_sent) {
        r.hold_m = s.goal_hold_m();
        ended = o.hold_s > 0 ? judged_hold(s, goal.header().stamp_s(), mission.params, o.hold_s)
                             : judged(s, goal.header().stamp_s(), mission.params);
        if (ended) break;
      }
      state_in = true;
    }
    if (cs.next() <= now) {
      ++cs.k;
      msg::SonarImage img;
      if (sonar.step(ss, now, img)) {
        stamp(img, seq_image, now, now, sonar.state_stamp_s());
        if (o.record_pings) d.ping_stamps_s.push_back(img.ping_stamp_s());
        msg::ObstacleMap map;
        if (modeller.on_image(ms, img, map)) {
          stamp(map, seq_map, now, img.ping_stamp_s(), img.ping_stamp_s());
          if (o.record_pings) d.map_stamps.push_back({now, img.ping_stamp_s()});
          shapes.check(map, r);
          planner.on_map(map);
          d.last_map = std::move(map);
          plan(runtime::Wake::kInput, true);
          path_stamp = now;
        }
      }
    }
    if (tp.due(now)) {
      plan(runtime::Wake::kRate, false);
      path_stamp = now;
    }
    const bool took = state_in || path_stamp >= 0.0;
    if (took || ta.due(now))
      command(ta.due(now) ? runtime::Wake::kRate : runtime::Wake::kInput, took, path_stamp);
    // The timeout bounds the way to the goal; a hold flies on after it.
    const bool holding = o.hold_s > 0 && r.hold_m >= 0;
    if (goal_sent && !holding && now - o.goal_at_s > timeout) break;
  }
  const double goal_s = o.goal_at_s;
  if (ended) {
    r.outcome = ended->outcome;
    r.reason = ended->reason;
    now = ended->at_s;  // the step it happened at, not the state that carried it
  } else {
    const Judged j = timed_out(timeout, now);
    r.outcome = j.outcome;
    r.reason = j.reason;
  }
  r.sim_s = now - goal_s;
  d.meta["runner"] = "sim";
  d.meta["seed"] = std::to_string(o.seed);
  d.meta["outcome"] = std::string(to_string(r.outcome));
  d.meta["reason"] = r.reason;
  if (r.hold_m >= 0) d.meta["hold_m"] = config::format_number(r.hold_m);
  if (o.hold_s > 0) d.meta["hold_s"] = config::format_number(o.hold_s);
  d.meta["goal_sim_s"] = config::format_number(goal_s);
  d.meta["end_sim_s"] = config::format_number(now);
  d.meta["mission_file"] = mission.file;
  d.meta["scenario_file"] = mission.scenario_file;
  const std::pair<const char*, const runtime::Status*> statuses[] = {
      {"vehicle", &vs}, {"sonar", &ss}, {"modeller", &ms}, {"planner", &ps}, {"autopilot", &as}};
  for (const auto& [name, st] : statuses) {
    d.health.push_back(health_of(name, *st, now));
    d.health_rx.push_back(now);
  }
  d.sonar_range_m = sp.sonar.range_max_m;
  d.sonar_fov_rad = sp.sonar.fov_horizontal_deg * std::numbers::pi / 180.0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace taut::harness

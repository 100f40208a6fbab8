// taut plan: one-shot planning on a scenario's obstacles, treated as fully known: grown by
// d_c into C-obstacles, then the same planner taut-planner runs each cycle. Moving obstacles
// are planned against where they will be (planning/moving.hpp), from t = 0.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "commands.hpp"
#include "common/config/config.hpp"
#include "common/geometry/geometry.hpp"
#include "common/planning/planner.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/data_path.hpp"
#include "common/util/json.hpp"
#include "common/util/text.hpp"
#include "tool_support.hpp"

namespace taut::cli {

namespace {

util::Args plan_options() {
  util::Args a;
  a.option("scenario", "FILE", "scenario with the obstacles (required)")
      .option("from", "X,Y", "start [north, east] in metres (default: the scenario's start)")
      .option("to", "X,Y", "goal [north, east] in metres (default: the scenario's goal)")
      .option("current", "SPEED,DIR_DEG",
              "current speed [m/s] and the direction it flows toward "
              "[deg, clockwise from north]",
              "0,0")
      .number("speed", "MPS", "vehicle speed through water c_u [m/s]", "1.5", 0.1, 2.5)
      .number("clearance", "M", "d_c: growth of the obstacles into C-obstacles [m]",
              config::format_number(geometry::kDefaultClearanceM), 0.0, 500.0)
      .flag("json", "print the plan as one JSON object");
  return a;
}

// The problem the options and the scenario pose (without its obstacles); false, the reason
// printed, when an option is malformed or puts the start or the goal out of bounds or inside
// an obstacle.
bool pose_problem(const util::Args& a, const scenario::Scenario& sc, planning::Problem& pr) {
  pr.start = sc.start;
  pr.goal = sc.goal;
  double x, y, cv = 0, dir = 0;
  if (a.has("from")) {
    if (!parse_pair(a.get("from"), x, y)) {
      std::fprintf(stderr, "taut plan: --from: expected X,Y in metres, got '%s'\n",
                   a.get("from").c_str());
      return false;
    }
    pr.start = {x, y};
  }
  if (a.has("to")) {
    if (!parse_pair(a.get("to"), x, y)) {
      std::fprintf(stderr, "taut plan: --to: expected X,Y in metres, got '%s'\n",
                   a.get("to").c_str());
      return false;
    }
    pr.goal = {x, y};
  }
  // The bounds and the obstacles a scenario file's start and goal are checked against.
  for (const auto& [option, q] : {std::pair{"from", pr.start}, std::pair{"to", pr.goal}}) {
    const char* what = std::string_view(option) == "from" ? "start" : "goal";
    if (!(std::abs(q.x()) <= scenario::kBound_m && std::abs(q.y()) <= scenario::kBound_m)) {
      std::fprintf(stderr,
                   "taut plan: --%s: the %s (%g, %g) is out of bounds (each coordinate within "
                   "+-%g m, as in scenario files)\n",
                   option, what, q.x(), q.y(), scenario::kBound_m);
      return false;
    }
    for (const auto& o : sc.obstacles) {
      if (boost::geometry::disjoint(q, o.shape)) continue;
      std::fprintf(stderr, "taut plan: --%s: the %s (%g, %g) lies inside obstacle '%s' of %s\n",
                   option, what, q.x(), q.y(), o.name.c_str(), sc.name.c_str());
      return false;
    }
  }
  if (!parse_pair(a.get("current"), cv, dir) || cv < 0) {
    std::fprintf(stderr, "taut plan: --current: expected SPEED,DIR_DEG with SPEED >= 0, got '%s'\n",
                 a.get("current").c_str());
    return false;
  }
  pr.c_u_mps = a.get_double("speed");  // in range: the parser checked it
  pr.c_v_mps = cv;
  pr.psi_c_rad = dir * std::numbers::pi / 180.0;
  return true;
}

struct Timed {
  planning::Plan plan;
  double grow_s = 0, plan_s = 0;
};

void print_json(const scenario::Scenario& sc, const planning::Problem& pr, const Timed& t) {
  const planning::Plan& p = t.plan;
  const double plan_s = t.plan_s, grow_s = t.grow_s;
  util::JsonWriter j;
  j.begin_object();
  j.field("scenario", sc.name);
  j.field("status", planning::status_name(p.status));
  j.field("reason", p.reason);
  j.field("refused", p.refused);
  j.key("cost_s");
  if (std::isfinite(p.cost_s) && p.status != planning::Status::kNoPath)
    j.value(p.cost_s);
  else
    j.null();
  j.field("length_m", p.length_m);
  j.field("first_heading_deg", p.first_heading_rad * 180.0 / std::numbers::pi);
  j.field("graph_nodes", static_cast<std::uint64_t>(p.graph_nodes));
  j.field("graph_links_evaluated", static_cast<std::uint64_t>(p.graph_edges));
  j.field("cb_vertices", static_cast<std::uint64_t>(geometry::vertex_count(pr.cb)));
  j.field("min_fillet_radius_m", p.min_fillet_radius_m);  // null when infinite
  j.field("planning_time_s", plan_s);
  j.field("growth_time_s", grow_s);
  j.key("path");
  j.begin_array();
  auto point = [&](const geometry::Point& q) {
    j.begin_array();
    j.value(q.x());
    j.value(q.y());
    j.end_array();
  };
  if (!p.segments.empty()) point(p.segments.front().start);
  for (const auto& s : p.segments) point(s.end);
  j.end_array();
  j.key("legs");  // per segment: its planned duration and through-water speed
  j.begin_array();
  for (const auto& s : p.segments) {
    j.begin_object();
    j.field("travel_time_s", s.travel_time_s);
    j.field("speed_mps", s.speed_mps);
    j.end_object();
  }
  j.end_array();
  j.field("moving_obstacles", static_cast<std::uint64_t>(pr.moving.size()));
  j.end_object();
  std::printf("%s\n", j.str().c_str());
}

void print_text(const scenario::Scenario& sc, const planning::Problem& pr, const Timed& t) {
  const planning::Plan& p = t.plan;
  const double plan_s = t.plan_s, grow_s = t.grow_s, clearance = pr.clearance_m;
  std::printf("scenario %s: %s%s%s\n", sc.name.c_str(), planning::status_name(p.status),
              p.reason.empty() ? "" : ": ", p.reason.c_str());
  if (!p.segments.empty()) {
    std::printf("path (north, east) [m]:\n  %.2f, %.2f\n", p.segments.front().start.x(),
                p.segments.front().start.y());
    for (const auto& s : p.segments) {
      char slow[64] = "";
      if (s.speed_mps > 0 && s.speed_mps < pr.c_u_mps - 1e-6) {
        std::snprintf(slow, sizeof slow, ", slowed to %.2f m/s", s.speed_mps);
      }
      std::printf("  %.2f, %.2f   (%.1f m, %.1f s%s%s)\n", s.end.x(), s.end.y(), s.length_m,
                  s.travel_time_s, s.along_obstacle ? ", along an obstacle" : "", slow);
    }
  }
  if (!p.segments.empty()) {
    std::printf("cost %.2f s, length %.2f m, first heading %.2f deg\n", p.cost_s, p.length_m,
                p.first_heading_rad * 180.0 / std::numbers::pi);
  }
  if (std::isfinite(p.min_fillet_radius_m)) {
    std::printf("tightest corner: an arc of radius %.1f m fits (compare R_min)\n",
                p.min_fillet_radius_m);
  }
  std::printf("graph: %zu nodes, %zu links evaluated; C-obstacles: %zu vertices (d_c %g m)\n",
              p.graph_nodes, p.graph_edges, geometry::vertex_count(pr.cb), clearance);
  if (!pr.moving.empty()) {
    std::printf("moving obstacles: %zu, planned against where they will be from t = 0\n",
                pr.moving.size());
  }
  std::printf("time: planning %.3f ms, growth %.3f ms\n", plan_s * 1e3, grow_s * 1e3);
}

}  // namespace

int plan(const std::vector<std::string>& args) {
  util::Args a = plan_options();
  if (int rc =
          parse_or_exit(a, args, "taut plan --scenario FILE [options]",
                        "Plans once on a scenario's obstacles, treated as fully known, and prints "
                        "the path, its cost, the graph size and the planning time.",
                        false);
      rc >= 0) {
    return rc;
  }
  if (!a.has("scenario")) {
    std::fprintf(stderr, "taut plan: --scenario FILE is required\n");
    return 2;
  }
  scenario::Scenario sc;
  try {
    sc = scenario::load_scenario(util::find_data_file(a.get("scenario")));
  } catch (const config::ConfigError& e) {
    for (const auto& p : e.problems()) std::fprintf(stderr, "%s\n", p.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut plan: %s\n", e.what());
    return 2;
  }
  planning::Problem pr;
  if (!pose_problem(a, sc, pr)) return 2;
  const double clearance = a.get_double("clearance");  // in range: the parser checked it
  Timed t;
  const auto t0 = std::chrono::steady_clock::now();
  // Still obstacles grown into CB; moving ones planned against where they will be, from t = 0
  // (their track's velocity at 0; the plan is for a vehicle leaving the start then).
  const auto still = sc.still_shapes();
  pr.obstacles.assign(still.begin(), still.end());
  pr.cb = clearance > 0 ? geometry::grow(pr.obstacles, clearance) : geometry::unite(still);
  pr.clearance_m = clearance;
  for (const auto& o : sc.moving_obstacles()) {
    planning::MovingObstacle m;
    m.shape = o.shape_at(0.0);
    m.stamp_s = 0.0;
    m.velocity_mps = o.motion.velocity_at(0.0);
    pr.moving.push_back(std::move(m));
  }
  const auto t1 = std::chrono::steady_clock::now();
  planning::Planner planner;
  t.plan = planner.plan(pr);
  const auto t2 = std::chrono::steady_clock::now();
  t.grow_s = std::chrono::duration<double>(t1 - t0).count();
  t.plan_s = std::chrono::duration<double>(t2 - t1).count();
  if (a.has("json")) {
    print_json(sc, pr, t);
  } else {
    print_text(sc, pr, t);
  }
  return t.plan.status != planning::Status::kNoPath ? 0 : 1;
}

}  // namespace taut::cli

#include "common/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/planning/clearance_guard.hpp"
#include "common/planning/escape.hpp"
#include "common/planning/evade.hpp"
#include "common/planning/search.hpp"
#include "common/planning/shaping.hpp"

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

const char* status_name(Status s) {
  switch (s) {
    case Status::kOk:
      return "OK";
    case Status::kNoPath:
      return "NO_PATH";
    case Status::kGoalReached:
      return "GOAL_REACHED";
    case Status::kEscaping:
      return "ESCAPING";
    case Status::kWallFollowing:
      return "WALL_FOLLOWING";
  }
  return "?";
}

namespace {
// The reason a plan from a hair inside CB carries.
std::string boundary_note(const Exit& exit) {
  char b[96];
  std::snprintf(b, sizeof b, "on the C-obstacle boundary (%.3f m inside): planned from it",
                exit.depth_m);
  return b;
}
}  // namespace

bool enters(const geometry::MultiPolygon& cb, const Point& a, const Point& b) {
  return FreeSpace(cb).enters(a, b);
}

Search astar(const Problem& pr, Side restrict_to, double f_limit) {
  CornerGraph graph;
  graph.update(pr.cb);
  return CycleSearch(graph, pr).run(restrict_to, f_limit);
}

bool Graph::linked(std::size_t a, std::size_t b) const {
  const auto key = std::minmax(a, b);
  return std::find(links.begin(), links.end(),
                   std::pair<std::size_t, std::size_t>(key.first, key.second)) != links.end();
}

std::size_t Graph::node_at(const Point& p) const {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (bg::distance(nodes[i], p) <= 1e-9) return i;
  }
  return nodes.size();
}

Graph rb_visibility_graph(const Problem& pr) {
  Graph out;
  const FreeSpace space(pr.cb);
  const auto& corners = space.corners();
  out.nodes = {pr.start, pr.goal};
  for (const auto& c : corners) out.nodes.push_back(c.p);
  auto corner = [&](std::size_t i) { return i >= 2 ? &corners[i - 2] : nullptr; };
  for (std::size_t u = 0; u < out.nodes.size(); ++u) {
    for (std::size_t v = u + 1; v < out.nodes.size(); ++v) {
      const auto* cu = corner(u);
      const auto* cv = corner(v);
      if ((cu && !tangent(*cu, out.nodes[v])) || (cv && !tangent(*cv, out.nodes[u]))) continue;
      if (space.enters(out.nodes[u], out.nodes[v])) continue;
      out.links.push_back({u, v});
    }
  }
  return out;
}

void Planner::reset() {
  last_side_ = Side::kStraight;
  wall_.reset();
  last_valid_.reset();
  last_evasion_rad_.reset();
}

namespace {
bool moving(Status s) {
  return s == Status::kOk || s == Status::kEscaping || s == Status::kWallFollowing;
}

// The rest of `old` from q: to the end of the segment nearest q, then on as before.
Plan continued(const Plan& old, const Problem& pr) {
  Plan p = old;
  p.segments.clear();
  std::size_t from = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < old.segments.size(); ++i) {
    const double d =
        bg::distance(pr.start, geometry::Segment(old.segments[i].start, old.segments[i].end));
    if (d < best) best = d, from = i;
  }
  p.cost_s = p.length_m = 0;
  for (std::size_t i = from; i < old.segments.size(); ++i) {
    Segment s = old.segments[i];
    if (i == from) {
      s.start = pr.start;
      s.length_m = bg::distance(s.start, s.end);
      s.travel_time_s = edge_time(pr, s.start, s.end);
    }
    if (s.length_m <= 0.0) continue;
    p.cost_s += s.travel_time_s;
    p.length_m += s.length_m;
    p.segments.push_back(s);
  }
  if (!p.segments.empty()) {
    const auto& s = p.segments.front();
    p.first_heading_rad = std::atan2(s.end.y() - s.start.y(), s.end.x() - s.start.x());
  }
  return p;
}
}  // namespace

Plan Planner::plan(const Problem& in) {
  Plan p = guard(in, plan_unchecked(in));
  // No path (or none that passed the guard) with a vessel about: the defined manoeuvre, if
  // the stop would not keep clear of it (evade.hpp).
  if (p.status == Status::kNoPath && !in.moving.empty() &&
      bg::distance(in.start, in.goal) > in.goal_tolerance_m) {
    if (std::optional<Plan> e = evade(in, graph_.space(), last_evasion_rad_)) {
      if (!p.refused.empty()) e->refused = p.refused;
      e->graph_nodes = p.graph_nodes;
      e->graph_edges = p.graph_edges;
      last_evasion_rad_ =
          e->segments.empty() ? std::nullopt : std::optional<double>(e->first_heading_rad);
      return *e;
    }
  }
  last_evasion_rad_.reset();
  return p;
}

Plan Planner::guard(const Problem& in, Plan p) {
  if (!moving(p.status)) {
    if (p.status == Status::kGoalReached) last_valid_.reset();
    return p;
  }
  const ClearanceVerdict v = check_clearance(p, in);
  if (v.ok) {
    last_valid_ = p;
    return p;
  }
  ++refusals_;
  const std::string refused = "the planned path was refused: " + v.why();
  if (last_valid_) {
    Plan old = continued(*last_valid_, in);
    if (!old.segments.empty() && check_clearance(old, in).ok) {
      old.refused = refused;
      old.reason = refused + "; flying the last valid path";
      return old;
    }
  }
  Plan stop;
  stop.refused = refused;
  stop.reason = refused + "; no valid path to fall back on: stop";
  stop.graph_nodes = p.graph_nodes;
  stop.graph_edges = p.graph_edges;
  return stop;
}

Plan Planner::plan_unchecked(const Problem& in) {
  wall_.track(in.start, in.goal, last_side_);
  Plan failed;
  if (bg::distance(in.start, in.goal) <= in.goal_tolerance_m) {
    failed.status = Status::kGoalReached;
    failed.reason = "within the goal tolerance";
    return failed;
  }
  graph_.update(in.cb);
  const FreeSpace& space = graph_.space();
  if (space.strictly_inside(in.goal)) {
    failed.reason = "the goal lies inside a C-obstacle";
    return failed;
  }
  const Exit exit = find_exit(space, in, p_);
  if (exit.kind == Exit::Kind::kTrapped) {
    failed.reason = "inside a C-obstacle with no way out nearby";
    return failed;
  }
  Problem pr = in;
  pr.start = exit.from;
  CycleSearch search(graph_, pr);
  std::optional<Plan> following;
  if (wall_.active()) following = plan_wall_following(pr, search, exit, in.start);
  Plan chosen;
  if (following) {
    chosen = std::move(*following);
  } else {
    chosen = plan_best(pr, search, in.start);
    if (chosen.status == Status::kNoPath) return chosen;
    if (exit.kind == Exit::Kind::kOnBoundary) chosen.reason = boundary_note(exit);
    if (exit.kind == Exit::Kind::kLeg) {
      chosen.status = Status::kEscaping;
      chosen.reason = "inside a C-obstacle: leaving it by the shortest way first";
      if (!std::isfinite(exit.leg.travel_time_s)) {
        chosen.reason += " (against a current this strong the way out cannot be made good)";
      }
    }
  }
  if (exit.kind == Exit::Kind::kLeg) prepend(chosen, exit.leg);
  return chosen;
}

// The best path on the side the doubling search explores (the other if none there); nothing
// when there is no path at all.
std::optional<Plan> Planner::plan_wall_following(const Problem& pr, CycleSearch& search,
                                                 const Exit& exit, const Point& vehicle) {
  const Side side = wall_.side(pr.start);
  Search s = search.run(side);
  if (!std::isfinite(s.cost_s)) s = search.run(Side::kStraight);
  if (!std::isfinite(s.cost_s)) return std::nullopt;
  Plan chosen = to_plan(pr, s, graph_.space(), p_.capture_radius_m, vehicle);
  chosen.status = exit.kind == Exit::Kind::kLeg ? Status::kEscaping : Status::kWallFollowing;
  chosen.reason = std::string("searching the ") + (side == Side::kRight ? "right" : "left") +
                  " side out to " + std::to_string(static_cast<int>(wall_.leash_m())) +
                  " m (doubling)";
  if (exit.kind == Exit::Kind::kOnBoundary) chosen.reason += "; " + boundary_note(exit);
  last_side_ = chosen.side;
  return chosen;
}

// The best path, and the best on each side of the line start-goal; ties ranked (section
// III-D-1), then the hysteresis.
Plan Planner::plan_best(const Problem& pr, CycleSearch& search, const Point& vehicle) {
  const Search best = search.run();
  if (!std::isfinite(best.cost_s)) {
    Plan failed;
    failed.reason = pr.c_v_mps >= pr.c_u_mps ? "no path: the current is too strong"
                                             : "no path in the current model";
    failed.graph_nodes = best.nodes;
    failed.graph_edges = best.edges;
    return failed;
  }
  const FreeSpace& space = graph_.space();
  std::vector<Plan> candidates{to_plan(pr, best, space, p_.capture_radius_m, vehicle)};
  const double c_best = best.cost_s;
  // The best path on the other side of the line, only as far as it could still matter: a
  // tie, or last cycle's side within the hysteresis. The best path is its own side's best.
  const Side best_side = candidates.front().side;
  if (best_side != Side::kStraight) {
    const Side other = best_side == Side::kRight ? Side::kLeft : Side::kRight;
    const double slack = std::max(p_.tie_tolerance, last_side_ == other ? p_.hysteresis : 0.0);
    const Search s = search.run(other, c_best * (1.0 + slack) * (1.0 + 1e-12));
    if (std::isfinite(s.cost_s))
      candidates.push_back(to_plan(pr, s, space, p_.capture_radius_m, vehicle));
  }
  const auto rank = [&](const Plan& a, const Plan& b) {
    const double tol = p_.tie_tolerance * c_best;
    if (std::abs(a.cost_s - b.cost_s) > tol) return a.cost_s < b.cost_s;
    if (std::abs(a.along_obstacle_m - b.along_obstacle_m) > 1e-6)
      return a.along_obstacle_m < b.along_obstacle_m;
    if (std::abs(a.unknown_m - b.unknown_m) > 1e-6) return a.unknown_m < b.unknown_m;
    return (a.side == Side::kRight) > (b.side == Side::kRight);
  };
  std::sort(candidates.begin(), candidates.end(), rank);
  Plan chosen = candidates.front();
  // Hysteresis: keep last cycle's side while it stays near the best.
  if (last_side_ != Side::kStraight && chosen.side != last_side_) {
    for (const auto& c : candidates) {
      if (c.side == last_side_ && c.cost_s <= c_best * (1.0 + p_.hysteresis)) {
        chosen = c;
        break;
      }
    }
  }
  last_side_ = chosen.side;
  std::size_t nodes = 0, edges = 0, exp = 0;
  for (const auto& c : candidates) {
    nodes = std::max(nodes, c.graph_nodes);
    edges += c.graph_edges;
    exp += c.expansions;
  }
  chosen.graph_nodes = nodes;
  chosen.graph_edges = edges;
  chosen.expansions = exp;
  return chosen;
}

}  // namespace taut::planning

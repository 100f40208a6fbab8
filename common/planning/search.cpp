#include "common/planning/search.hpp"

#include <algorithm>
#include <cmath>
#include <queue>

#include "common/vehicle/velocity_triangle.hpp"

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
// Nodes: 0 q_init, 1 q_goal, 2 + id corner id.
constexpr std::uint32_t kStart = 0, kGoal = 1, kFirstCorner = 2;
}  // namespace

double edge_time(const Problem& pr, const Point& a, const Point& b) {
  const double len = bg::distance(a, b);
  if (len <= 0.0) return 0.0;
  const double theta = std::atan2(b.y() - a.y(), b.x() - a.x());
  return vehicle::travel_time(len, pr.c_u_mps, pr.c_v_mps, pr.psi_c_rad - theta);
}

CycleSearch::CycleSearch(CornerGraph& graph, const Problem& pr) : graph_(graph), pr_(pr) {
  for (std::uint32_t id : graph_.alive()) {
    if (tangent(graph_.corner(id), pr.start)) from_start_.push_back(id);
  }
  first_waypoint_ = kFirstCorner + static_cast<std::uint32_t>(graph_.id_count());
  if (!pr.moving.empty()) {
    // The straight line's ground speed, for where the vehicle meets each obstacle.
    const double t = edge_time(pr, pr.start, pr.goal);
    const double gs = std::isfinite(t) && t > 0 ? bg::distance(pr.start, pr.goal) / t : pr.c_u_mps;
    for (const Point& w :
         pass_waypoints(pr.moving, pr.start, pr.goal, pr.now_s, gs,
                        pr.clearance_m + pr.moving_params.plan_margin_m, pr.moving_params)) {
      if (!graph_.space().strictly_inside(w)) waypoints_.push_back(w);
    }
  }
}

double CycleSearch::turn_sweep(const Point& to) const {
  if (!pr_.course_rad || !(pr_.turn_radius_m > 0.0)) return 0.0;
  const double course = std::atan2(to.y() - pr_.start.y(), to.x() - pr_.start.x());
  const double delta = std::abs(std::remainder(course - *pr_.course_rad, 2.0 * M_PI));
  return pr_.turn_radius_m * (1.0 - std::cos(delta));
}

bool CycleSearch::is_corner(std::uint32_t node) const {
  return node >= kFirstCorner && node < first_waypoint_;
}

Point CycleSearch::point(std::uint32_t node) const {
  if (node == kStart) return pr_.start;
  if (node == kGoal) return pr_.goal;
  if (node >= first_waypoint_) return waypoints_[node - first_waypoint_];
  return graph_.corner(node - kFirstCorner).p;
}

bool CycleSearch::link_free(std::uint32_t a, std::uint32_t b) {
  if (is_corner(a) && is_corner(b)) return graph_.link_free(a - kFirstCorner, b - kFirstCorner);
  const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  const auto [it, fresh] = free_.try_emplace(key, false);
  if (fresh) it->second = !graph_.space().enters(point(a), point(b));
  return it->second;
}

Search CycleSearch::run(Side restrict_to, double f_limit) {
  Search out;
  const std::size_t n = first_waypoint_ + waypoints_.size();
  out.nodes = kFirstCorner + graph_.alive().size() + waypoints_.size();
  const double side_tol = kEps * std::max(1.0, bg::comparable_distance(pr_.start, pr_.goal));
  const auto allowed = [&](const Point& p) {
    if (restrict_to == Side::kStraight) return true;
    const int s = orient(pr_.start, pr_.goal, p, side_tol);
    return restrict_to == Side::kRight ? s >= 0 : s <= 0;
  };
  const auto h = [&](const Point& p) { return edge_time(pr_, p, pr_.goal); };

  // c: the link's duration (eq. 6's time, or a slower leg's); timed: checked against the
  // moving obstacles at that duration already.
  struct Entry {
    double f, g;
    std::uint32_t node, parent;
    double c = 0;
    bool timed = false;
    bool operator>(const Entry& o) const { return f > o.f; }
  };
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<double> g(n, kInf);
  std::vector<std::uint32_t> parent(n, kNone);
  std::vector<bool> closed(n, false);
  std::vector<double> leg(n, 0.0);
  const bool moving = !pr_.moving.empty();
  open.push({h(pr_.start), 0.0, kStart, kNone});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.f > f_limit) break;  // nothing within the limit is left
    if (closed[e.node]) continue;
    if (e.parent != kNone && !e.timed) {
      ++out.edges;
      if (!link_free(e.parent, e.node)) continue;
      if (moving) {
        // Flown from when the vehicle reaches the parent (closed: its time is final).
        // With the planning margin, and the first leg with its turn's sweep (problem.hpp).
        const double t0 = pr_.now_s + g[e.parent];
        double need = pr_.clearance_m + pr_.moving_params.plan_margin_m;
        if (e.parent == kStart) need += turn_sweep(point(e.node));
        const auto d = clear_duration(pr_.moving, point(e.parent), point(e.node), t0, e.c, need,
                                      pr_.c_u_mps, pr_.c_v_mps, pr_.psi_c_rad, pr_.moving_params,
                                      pr_.now_s + pr_.moving_params.horizon_s);
        if (!d) continue;
        if (*d > e.c) {  // a slower leg: back in the queue at its later arrival
          open.push({e.f + (*d - e.c), e.g + (*d - e.c), e.node, e.parent, *d, true});
          continue;
        }
      }
    }
    closed[e.node] = true;
    g[e.node] = e.g;
    parent[e.node] = e.parent;
    leg[e.node] = e.c;
    ++out.expansions;
    if (e.node == kGoal) break;
    const Point from = point(e.node);
    const auto relax = [&](std::uint32_t to) {
      if (closed[to]) return;
      const Point p = point(to);
      const double c = edge_time(pr_, from, p);
      if (!std::isfinite(c)) return;
      open.push({e.g + c + h(p), e.g + c, to, e.node, c, false});
    };
    const bool corner = is_corner(e.node);
    if (!corner || tangent(graph_.corner(e.node - kFirstCorner), pr_.goal)) relax(kGoal);
    if (e.node == kStart || corner) {
      const auto& next = e.node == kStart ? from_start_ : graph_.partners(e.node - kFirstCorner);
      for (std::uint32_t id : next) {
        if (allowed(graph_.corner(id).p)) relax(kFirstCorner + id);
      }
    } else {  // a waypoint: to every corner tangent toward it
      for (std::uint32_t id : graph_.alive()) {
        if (tangent(graph_.corner(id), from) && allowed(graph_.corner(id).p)) {
          relax(kFirstCorner + id);
        }
      }
    }
    for (std::uint32_t j = 0; j < waypoints_.size(); ++j) {
      const std::uint32_t w = first_waypoint_ + j;
      if (w == e.node || !allowed(waypoints_[j])) continue;
      // Out of a corner only where the link is tangent there (the band wraps it).
      if (corner && !tangent(graph_.corner(e.node - kFirstCorner), waypoints_[j])) continue;
      relax(w);
    }
  }
  if (std::isfinite(g[kGoal])) {
    out.cost_s = g[kGoal];
    for (std::uint32_t v = kGoal; v != kNone; v = parent[v]) {
      out.points.push_back(point(v));
      if (moving && parent[v] != kNone) out.leg_s.push_back(leg[v]);
    }
    std::reverse(out.points.begin(), out.points.end());
    std::reverse(out.leg_s.begin(), out.leg_s.end());
  }
  return out;
}

}  // namespace taut::planning

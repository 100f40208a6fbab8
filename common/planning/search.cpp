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
}

Point CycleSearch::point(std::uint32_t node) const {
  if (node == kStart) return pr_.start;
  if (node == kGoal) return pr_.goal;
  return graph_.corner(node - kFirstCorner).p;
}

bool CycleSearch::link_free(std::uint32_t a, std::uint32_t b) {
  if (a >= kFirstCorner && b >= kFirstCorner)
    return graph_.link_free(a - kFirstCorner, b - kFirstCorner);
  const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
  const auto [it, fresh] = free_.try_emplace(key, false);
  if (fresh) it->second = !graph_.space().enters(point(a), point(b));
  return it->second;
}

Search CycleSearch::run(Side restrict_to, double f_limit) {
  Search out;
  const std::size_t n = kFirstCorner + graph_.id_count();
  out.nodes = kFirstCorner + graph_.alive().size();
  const double side_tol = kEps * std::max(1.0, bg::comparable_distance(pr_.start, pr_.goal));
  const auto allowed = [&](std::uint32_t id) {
    if (restrict_to == Side::kStraight) return true;
    const int s = orient(pr_.start, pr_.goal, graph_.corner(id).p, side_tol);
    return restrict_to == Side::kRight ? s >= 0 : s <= 0;
  };
  const auto h = [&](const Point& p) { return edge_time(pr_, p, pr_.goal); };

  struct Entry {
    double f, g;
    std::uint32_t node, parent;
    bool operator>(const Entry& o) const { return f > o.f; }
  };
  constexpr std::uint32_t kNone = 0xffffffffu;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::vector<double> g(n, kInf);
  std::vector<std::uint32_t> parent(n, kNone);
  std::vector<bool> closed(n, false);
  open.push({h(pr_.start), 0.0, kStart, kNone});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (e.f > f_limit) break;  // nothing within the limit is left
    if (closed[e.node]) continue;
    if (e.parent != kNone) {
      ++out.edges;
      if (!link_free(e.parent, e.node)) continue;
    }
    closed[e.node] = true;
    g[e.node] = e.g;
    parent[e.node] = e.parent;
    ++out.expansions;
    if (e.node == kGoal) break;
    const Point from = point(e.node);
    const auto relax = [&](std::uint32_t to) {
      if (closed[to]) return;
      const Point p = point(to);
      const double c = edge_time(pr_, from, p);
      if (!std::isfinite(c)) return;
      open.push({e.g + c + h(p), e.g + c, to, e.node});
    };
    if (e.node == kStart || tangent(graph_.corner(e.node - kFirstCorner), pr_.goal)) relax(kGoal);
    const auto& next = e.node == kStart ? from_start_ : graph_.partners(e.node - kFirstCorner);
    for (std::uint32_t id : next) {
      if (allowed(id)) relax(kFirstCorner + id);
    }
  }
  if (std::isfinite(g[kGoal])) {
    out.cost_s = g[kGoal];
    for (std::uint32_t v = kGoal; v != kNone; v = parent[v]) out.points.push_back(point(v));
    std::reverse(out.points.begin(), out.points.end());
  }
  return out;
}

}  // namespace taut::planning

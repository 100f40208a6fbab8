#include "common/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <queue>
#include <unordered_map>

#include <boost/geometry/index/rtree.hpp>

#include "common/vehicle/velocity_triangle.hpp"

namespace taut::planning {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using geometry::Box;
using geometry::MultiPolygon;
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

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

int orient(const Point& o, const Point& a, const Point& b, double tol) {
  const double c = cross(o, a, b);
  return c > tol ? 1 : (c < -tol ? -1 : 0);
}

// CB prepared for segment queries: edges in an R-tree, polygons with their boxes.
class Obstacles {
 public:
  struct Edge {
    Point a, b;
  };
  struct Corner {
    Point p, prev, next;
    int ring;  // global ring id
    int index, ring_size;
  };
  explicit Obstacles(const MultiPolygon& cb) : cb_(cb) {
    int ring_id = 0;
    std::vector<std::pair<Box, std::size_t>> boxes;
    auto add_ring = [&](const geometry::Ring& closed) {
      // Distinct consecutive vertices only (buffer output can repeat a point).
      std::vector<Point> r;
      for (std::size_t i = 0; i + 1 < closed.size(); ++i) {
        if (r.empty() || bg::comparable_distance(r.back(), closed[i]) > 1e-18)
          r.push_back(closed[i]);
      }
      while (r.size() > 1 && bg::comparable_distance(r.back(), r.front()) <= 1e-18) r.pop_back();
      const int n = static_cast<int>(r.size());
      if (n < 3) return;
      for (int i = 0; i < n; ++i) {
        const Point& p = r[static_cast<std::size_t>(i)];
        const Point& prev = r[static_cast<std::size_t>((i + n - 1) % n)];
        const Point& next = r[static_cast<std::size_t>((i + 1) % n)];
        edges_.push_back({p, next});
        boxes.push_back({Box(Point(std::min(p.x(), next.x()), std::min(p.y(), next.y())),
                             Point(std::max(p.x(), next.x()), std::max(p.y(), next.y()))),
                         edges_.size() - 1});
        // A corner the band can wrap: the ring turns left here (interior angle < 180 deg)
        // for outer rings (counter-clockwise) and holes (clockwise) alike.
        if (cross(prev, p, next) > 0.0) corners_.push_back({p, prev, next, ring_id, i, n});
      }
      ++ring_id;
    };
    for (const auto& poly : cb) {
      add_ring(poly.outer());
      for (const auto& h : poly.inners()) add_ring(h);
      Box b;
      bg::envelope(poly, b);
      poly_boxes_.push_back(b);
    }
    tree_ = bgi::rtree<std::pair<Box, std::size_t>, bgi::rstar<16>>(boxes.begin(), boxes.end());
  }
  const std::vector<Corner>& corners() const { return corners_; }
  const std::vector<Edge>& edges() const { return edges_; }

  // Inside CB by more than `tol` (a point rounding puts a hair inside a boundary edge is
  // on the boundary, not inside).
  bool strictly_inside(const Point& p, double tol = 1e-7) const {
    for (std::size_t i = 0; i < cb_.size(); ++i) {
      if (!bg::within(p, poly_boxes_[i]) || !bg::within(p, cb_[i])) continue;
      double d = kInf;
      auto ring_distance = [&](const geometry::Ring& r) {
        const geometry::Linestring ls(r.begin(), r.end());
        d = std::min(d, static_cast<double>(bg::distance(p, ls)));
      };
      ring_distance(cb_[i].outer());
      for (const auto& h : cb_[i].inners()) ring_distance(h);
      if (d > tol) return true;
    }
    return false;
  }

  // Within `tol` of CB's boundary (edges found through the R-tree, not by a scan of CB).
  bool on_boundary(const Point& p, double tol) const {
    const Box q(Point(p.x() - tol, p.y() - tol), Point(p.x() + tol, p.y() + tol));
    hits_.clear();
    tree_.query(bgi::intersects(q), std::back_inserter(hits_));
    for (const auto& h : hits_) {
      const Edge& e = edges_[h.second];
      if (bg::distance(p, geometry::Segment(e.a, e.b)) <= tol) return true;
    }
    return false;
  }

  // enters() for the link between nodes i and j of this cycle's graph (0 q_init, 1 q_goal,
  // 2 + corner index), remembered: a cycle's searches (the best path, the other side, wall
  // following) test many of the same links. Valid for one q_init and q_goal only: an
  // Obstacles lives for one planning cycle.
  bool link_blocked(std::size_t i, std::size_t j, const Point& a, const Point& b) const {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(i, j)) << 32) | std::max(i, j);
    const auto [it, fresh] = memo_.try_emplace(key, false);
    if (fresh) it->second = enters(a, b);
    return it->second;
  }

  // Does segment a-b enter the interior of CB?
  bool enters(const Point& a, const Point& b) const {
    const double len = bg::distance(a, b);
    const double tol = kEps * std::max(1.0, len * len);  // points on the segment's own line
    std::vector<double> cuts{0.0, 1.0};
    hits_.clear();
    // The segment itself as the predicate: a long diagonal's box would hold many more edges.
    tree_.query(bgi::intersects(geometry::Segment(a, b)), std::back_inserter(hits_));
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    for (const auto& h : hits_) {
      const Edge& e = edges_[h.second];
      // Cross products scale with the lengths of the two vectors: a tolerance per test.
      const double tol_e = kEps * std::max(1.0, len * static_cast<double>(bg::distance(e.a, e.b)));
      const int o1 = orient(a, b, e.a, tol_e), o2 = orient(a, b, e.b, tol_e);
      const int o3 = orient(e.a, e.b, a, tol_e), o4 = orient(e.a, e.b, b, tol_e);
      if (o1 * o2 < 0 && o3 * o4 < 0) return true;  // proper crossing
      // Boundary points on the segment split it; each piece is tested at its middle.
      for (const Point* v : {&e.a, &e.b}) {
        if (orient(a, b, *v, tol) != 0) continue;
        const double t = ((v->x() - a.x()) * dx + (v->y() - a.y()) * dy) / (len * len);
        if (t > 0.0 && t < 1.0) cuts.push_back(t);
      }
    }
    std::sort(cuts.begin(), cuts.end());
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
      if (cuts[i + 1] - cuts[i] < 1e-12) continue;
      const double t = 0.5 * (cuts[i] + cuts[i + 1]);
      if (strictly_inside(Point(a.x() + t * dx, a.y() + t * dy))) return true;
    }
    return false;
  }

 private:
  const MultiPolygon& cb_;
  std::vector<Edge> edges_;
  std::vector<Corner> corners_;
  std::vector<Box> poly_boxes_;
  bgi::rtree<std::pair<Box, std::size_t>, bgi::rstar<16>> tree_;
  mutable std::vector<std::pair<Box, std::size_t>> hits_;
  mutable std::unordered_map<std::uint64_t, bool> memo_;
};

double edge_time(const Problem& pr, const Point& a, const Point& b) {
  const double len = bg::distance(a, b);
  if (len <= 0.0) return 0.0;
  const double theta = std::atan2(b.y() - a.y(), b.x() - a.x());
  return vehicle::travel_time(len, pr.c_u_mps, pr.c_v_mps, pr.psi_c_rad - theta);
}

// The line through the corner toward q leaves both ring neighbours on one side: the band
// wraps the corner instead of cutting into it.
// (The planner's innermost test: two cross products, no square root.)
bool tangent(const Obstacles::Corner& c, const Point& q) {
  const double qx = q.x() - c.p.x(), qy = q.y() - c.p.y();
  const double tol = kEps * std::max(1.0, qx * qx + qy * qy);
  const double c1 = qx * (c.prev.y() - c.p.y()) - qy * (c.prev.x() - c.p.x());
  const double c2 = qx * (c.next.y() - c.p.y()) - qy * (c.next.x() - c.p.x());
  const int s1 = c1 > tol ? 1 : (c1 < -tol ? -1 : 0), s2 = c2 > tol ? 1 : (c2 < -tol ? -1 : 0);
  return s1 * s2 >= 0;
}

// Rule 2's "tangent segment to CB": every corner end of u-v (null: q_init or q_goal) is tangent.
bool tangent_at_ends(const Obstacles::Corner* cu, const Point& u, const Obstacles::Corner* cv,
                     const Point& v) {
  return (!cu || tangent(*cu, v)) && (!cv || tangent(*cv, u));
}

int side_of(const Problem& pr, const Point& p) {
  return orient(pr.start, pr.goal, p,
                kEps * std::max(1.0, bg::comparable_distance(pr.start, pr.goal)));
}

// The goal's (node 1) cost and the node sequence start (node 0) ... goal, if reached.
void finish(Search& out, const std::vector<double>& g, const std::vector<int>& parent,
            const std::vector<Point>& pts) {
  if (!std::isfinite(g[1])) return;
  out.cost_s = g[1];
  for (int v = 1; v >= 0; v = parent[static_cast<std::size_t>(v)])
    out.points.push_back(pts[static_cast<std::size_t>(v)]);
  std::reverse(out.points.begin(), out.points.end());
}

}  // namespace

bool enters(const MultiPolygon& cb, const Point& a, const Point& b) {
  return Obstacles(cb).enters(a, b);
}

double time_to_disc(const Plan& plan, const Point& goal, double radius) {
  double t = 0;
  for (const auto& s : plan.segments) {
    // |a + u (b - a) - g| = radius, the smallest u in [0, 1].
    const double dx = s.end.x() - s.start.x(), dy = s.end.y() - s.start.y();
    const double fx = s.start.x() - goal.x(), fy = s.start.y() - goal.y();
    const double a = dx * dx + dy * dy, b = 2 * (fx * dx + fy * dy),
                 c = fx * fx + fy * fy - radius * radius;
    if (c <= 0) return t;  // starts inside
    const double disc = b * b - 4 * a * c;
    if (a > 0 && disc >= 0) {
      const double u = (-b - std::sqrt(disc)) / (2 * a);
      if (u >= 0 && u <= 1) return t + u * s.travel_time_s;
    }
    t += s.travel_time_s;
  }
  return t;
}

namespace {
// A* over CB prepared once per planning cycle (the cycle's searches share it).
Search astar_over(const Obstacles& obs, const Problem& pr, Side restrict_to, double f_limit) {
  Search out;
  const auto& corners = obs.corners();
  // Nodes: 0 start, 1 goal, 2 + i corner i (those allowed on the requested side).
  std::vector<Point> pts{pr.start, pr.goal};
  std::vector<int> corner_of{-1, -1};
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const int s = side_of(pr, corners[i].p);
    if (restrict_to == Side::kRight && s < 0) continue;
    if (restrict_to == Side::kLeft && s > 0) continue;
    pts.push_back(corners[i].p);
    corner_of.push_back(static_cast<int>(i));
  }
  const std::size_t n = pts.size();
  out.nodes = n;
  // A node's id in the cycle's graph (the same in every search of the cycle).
  const auto id = [&](std::size_t k) {
    return corner_of[k] >= 0 ? 2 + static_cast<std::size_t>(corner_of[k]) : k;
  };
  const auto corner = [&](std::size_t k) {
    return corner_of[k] >= 0 ? &corners[static_cast<std::size_t>(corner_of[k])] : nullptr;
  };
  auto h = [&](std::size_t i) { return edge_time(pr, pts[i], pr.goal); };
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  std::vector<bool> closed(n, false);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[0] = 0.0;
  open.push({h(0), 0});
  while (!open.empty()) {
    const auto [f, u] = open.top();
    open.pop();
    if (f > f_limit) break;  // nothing within the limit is left
    if (closed[u]) continue;
    closed[u] = true;
    ++out.expansions;
    if (u == 1) break;
    const Obstacles::Corner* cu = corner(u);
    for (std::size_t v = 1; v < n; ++v) {
      if (closed[v] || v == u || !tangent_at_ends(cu, pts[u], corner(v), pts[v])) continue;
      const double c = edge_time(pr, pts[u], pts[v]);
      if (!std::isfinite(c) || g[u] + c >= g[v]) continue;
      ++out.edges;
      if (obs.link_blocked(id(u), id(v), pts[u], pts[v])) continue;
      g[v] = g[u] + c;
      parent[v] = static_cast<int>(u);
      open.push({g[v] + h(v), v});
    }
  }
  finish(out, g, parent, pts);
  return out;
}
}  // namespace

Search astar(const Problem& pr, Side restrict_to, double f_limit) {
  return astar_over(Obstacles(pr.cb), pr, restrict_to, f_limit);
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
  const Obstacles obs(pr.cb);
  const auto& corners = obs.corners();
  out.nodes = {pr.start, pr.goal};
  for (const auto& c : corners) out.nodes.push_back(c.p);
  auto corner = [&](std::size_t i) { return i >= 2 ? &corners[i - 2] : nullptr; };
  for (std::size_t u = 0; u < out.nodes.size(); ++u) {
    for (std::size_t v = u + 1; v < out.nodes.size(); ++v) {
      if (!tangent_at_ends(corner(u), out.nodes[u], corner(v), out.nodes[v])) continue;
      if (obs.enters(out.nodes[u], out.nodes[v])) continue;
      out.links.push_back({u, v});
    }
  }
  return out;
}

Search naive_dijkstra(const Problem& pr) {
  Search out;
  const Obstacles obs(pr.cb);
  std::vector<Point> pts{pr.start, pr.goal};
  for (const auto& poly : pr.cb) {
    auto add = [&](const geometry::Ring& r) {
      for (std::size_t i = 0; i + 1 < r.size(); ++i) pts.push_back(r[i]);
    };
    add(poly.outer());
    for (const auto& hole : poly.inners()) add(hole);
  }
  const std::size_t n = pts.size();
  out.nodes = n;
  std::vector<std::vector<std::pair<std::size_t, double>>> adj(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (obs.enters(pts[i], pts[j])) continue;
      ++out.edges;
      adj[i].push_back({j, edge_time(pr, pts[i], pts[j])});
      adj[j].push_back({i, edge_time(pr, pts[j], pts[i])});
    }
  }
  std::vector<double> g(n, kInf);
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[0] = 0;
  open.push({0.0, 0});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > g[u]) continue;
    ++out.expansions;
    for (const auto& [v, c] : adj[u]) {
      if (g[u] + c < g[v]) {
        g[v] = g[u] + c;
        parent[v] = static_cast<int>(u);
        open.push({g[v], v});
      }
    }
  }
  finish(out, g, parent, pts);
  return out;
}

namespace {

// `vehicle`: where psi_d is aimed from, q(t) itself (pr.start is the nearest boundary point
// when q(t) is a hair inside CB, so a vehicle there is steered back out).
Plan to_plan(const Problem& pr, const Search& s, const Obstacles& obs, double capture_radius_m,
             const Point& vehicle) {
  Plan p;
  p.status = Status::kOk;
  p.cost_s = s.cost_s;
  p.graph_nodes = s.nodes;
  p.graph_edges = s.edges;
  p.expansions = s.expansions;
  double right = 0, left = 0;
  for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
    Segment seg;
    seg.start = s.points[i];
    seg.end = s.points[i + 1];
    seg.length_m = bg::distance(seg.start, seg.end);
    seg.travel_time_s = edge_time(pr, seg.start, seg.end);
    // Along an obstacle: the segment lies on CB's boundary (its middle does).
    const Point mid((seg.start.x() + seg.end.x()) / 2, (seg.start.y() + seg.end.y()) / 2);
    seg.along_obstacle = obs.on_boundary(mid, 1e-6) && obs.on_boundary(seg.start, 1e-6) &&
                         obs.on_boundary(seg.end, 1e-6);
    geometry::Linestring ls{seg.start, seg.end};
    double inside = 0;
    if (!pr.known_area.empty()) {
      bg::model::multi_linestring<geometry::Linestring> in;
      bg::intersection(ls, pr.known_area, in);
      inside = static_cast<double>(bg::length(in));
    }
    seg.unknown_length_m = std::max(0.0, seg.length_m - inside);
    seg.in_unknown = seg.unknown_length_m > 1e-6;
    p.length_m += seg.length_m;
    if (seg.along_obstacle) p.along_obstacle_m += seg.length_m;
    p.unknown_m += seg.unknown_length_m;
    p.segments.push_back(seg);
    const double c = cross(pr.start, pr.goal, seg.end);
    right = std::max(right, c);
    left = std::max(left, -c);
  }
  const double scale = kEps * std::max(1.0, bg::comparable_distance(pr.start, pr.goal));
  p.side = right > scale && right >= left ? Side::kRight
                                          : (left > scale ? Side::kLeft : Side::kStraight);
  // psi_d: toward the first node at least the capture radius away (else the last one).
  // Passing a node early cuts its corner by at most capture_radius_m x sin(turn).
  for (const auto& seg : p.segments) {
    if (bg::distance(vehicle, seg.end) < 1e-9) continue;
    p.first_heading_rad = std::atan2(seg.end.y() - vehicle.y(), seg.end.x() - vehicle.x());
    if (bg::distance(vehicle, seg.end) >= capture_radius_m) break;
  }
  for (std::size_t i = 0; i + 1 < p.segments.size(); ++i) {
    const auto& a = p.segments[i];
    const auto& b = p.segments[i + 1];
    const double ha = std::atan2(a.end.y() - a.start.y(), a.end.x() - a.start.x());
    const double hb = std::atan2(b.end.y() - b.start.y(), b.end.x() - b.start.x());
    const double turn = std::abs(std::remainder(hb - ha, 2.0 * std::numbers::pi));
    if (turn < 1e-9) continue;
    const double r = std::min(a.length_m, b.length_m) / (2.0 * std::tan(turn / 2.0));
    p.min_fillet_radius_m = std::min(p.min_fillet_radius_m, r);
  }
  return p;
}

// Puts the escape leg in front of a plan made from its end.
void prepend(Plan& p, const Segment& leg) {
  p.segments.insert(p.segments.begin(), leg);
  p.cost_s += leg.travel_time_s;
  p.length_m += leg.length_m;
  p.first_heading_rad = std::atan2(leg.end.y() - leg.start.y(), leg.end.x() - leg.start.x());
}

}  // namespace

void Planner::reset() {
  last_side_ = Side::kStraight;
  have_last_ = false;
  wf_active_ = false;
}

void Planner::track_progress(const Problem& pr) {
  const double d = bg::distance(pr.start, pr.goal);
  if (!have_last_ || bg::distance(pr.goal, goal_) > 1e-6) {  // a new goal: start afresh
    have_last_ = true;
    goal_ = pr.goal;
    last_pos_ = best_pos_ = pr.start;
    best_dist_ = d;
    stalled_m_ = 0;
    wf_active_ = false;
    return;
  }
  stalled_m_ += bg::distance(pr.start, last_pos_);
  last_pos_ = pr.start;
  if (d < best_dist_ - p_.wall_progress_m) {
    best_dist_ = d;
    best_pos_ = pr.start;
    stalled_m_ = 0;
  }
  if (wf_active_ && d < wf_origin_dist_ - p_.wall_progress_m) {
    wf_active_ = false;  // past the wall: plain planning again
    stalled_m_ = 0;
    best_dist_ = d;
    best_pos_ = pr.start;
  }
  if (!wf_active_ && p_.wall_trigger_m > 0 && stalled_m_ > p_.wall_trigger_m) {
    wf_active_ = true;
    wf_origin_ = best_pos_;
    wf_origin_dist_ = best_dist_;
    wf_leash_m_ = 0;  // set from the displacement at the first cycle below
    wf_side_ = last_side_ == Side::kLeft ? Side::kLeft : Side::kRight;
  }
}

// The side the doubling search explores now, flipping when the leash is reached.
Side Planner::search_side(const Problem& pr) {
  const double ux = goal_.x() - wf_origin_.x(), uy = goal_.y() - wf_origin_.y();
  const double n = std::max(1e-9, std::hypot(ux, uy));
  // Across the line origin -> goal: positive to the right (starboard of the course).
  const double lateral =
      (ux * (pr.start.y() - wf_origin_.y()) - uy * (pr.start.x() - wf_origin_.x())) / n;
  if (wf_leash_m_ == 0) wf_leash_m_ = std::max(p_.wall_trigger_m, std::abs(lateral));
  const double out = wf_side_ == Side::kRight ? lateral : -lateral;
  if (out >= wf_leash_m_) {
    wf_side_ = wf_side_ == Side::kRight ? Side::kLeft : Side::kRight;
    wf_leash_m_ *= 2.0;
  }
  return wf_side_;
}

Plan Planner::plan(const Problem& in) {
  Problem pr = in;
  track_progress(pr);
  Plan failed;
  if (bg::distance(pr.start, pr.goal) <= p_.goal_tolerance_m) {
    failed.status = Status::kGoalReached;
    failed.reason = "within the goal tolerance";
    return failed;
  }
  const Obstacles obs(pr.cb);
  if (obs.strictly_inside(pr.goal)) {
    failed.reason = "the goal lies inside a C-obstacle";
    return failed;
  }
  // Remark 2: q_init = q(t). Inside CB (drifted into the clearance): the shortest way out
  // first, then the plan from there. A hair inside (tracking a path along the boundary) is
  // on the boundary: the plan starts from the nearest boundary point.
  std::optional<Segment> escape;
  std::string boundary_note;  // "on the C-obstacle boundary ..." when q(t) is a hair inside CB
  if (obs.strictly_inside(pr.start)) {
    // The nearest boundary points first; the way out of each goes along its edge's outward
    // normal (right of the edge: outer rings run counter-clockwise, holes clockwise), and
    // the first that ends in free water wins.
    struct Exit {
      double d;
      Point on, at;  // the boundary point, and the escape leg's end beyond it
    };
    std::vector<Exit> exits;
    for (const auto& e : obs.edges()) {
      const double ex = e.b.x() - e.a.x(), ey = e.b.y() - e.a.y();
      const double l2 = ex * ex + ey * ey;
      if (l2 <= 0.0) continue;
      const double t = std::clamp(
          ((pr.start.x() - e.a.x()) * ex + (pr.start.y() - e.a.y()) * ey) / l2, 0.0, 1.0);
      const Point q(e.a.x() + t * ex, e.a.y() + t * ey);
      const double l = std::sqrt(l2);
      const Point out(q.x() + p_.escape_margin_m * ey / l, q.y() - p_.escape_margin_m * ex / l);
      exits.push_back({bg::distance(q, pr.start), q, out});
    }
    std::sort(exits.begin(), exits.end(), [](const Exit& a, const Exit& b) { return a.d < b.d; });
    if (!exits.empty() && exits.front().d <= p_.boundary_tolerance_m &&
        !obs.strictly_inside(exits.front().on)) {
      char b[96];
      std::snprintf(b, sizeof b, "on the C-obstacle boundary (%.3f m inside): planned from it",
                    exits.front().d);
      boundary_note = b;
      pr.start = exits.front().on;
    } else {
      const Exit* found = nullptr;
      for (std::size_t i = 0; i < exits.size() && i < 16; ++i) {
        if (!obs.strictly_inside(exits[i].at)) {
          found = &exits[i];
          break;
        }
      }
      if (!found) {
        failed.reason = "inside a C-obstacle with no way out nearby";
        return failed;
      }
      Segment leg;
      leg.start = pr.start;
      leg.end = found->at;
      leg.length_m = bg::distance(leg.start, leg.end);
      leg.travel_time_s = edge_time(pr, leg.start, leg.end);
      escape = leg;
      pr.start = found->at;
    }
  }

  if (wf_active_) {
    // Wall following: the best path on the side being searched (the other if none there).
    const Side side = search_side(pr);
    Search s = astar_over(obs, pr, side, kInf);
    if (!std::isfinite(s.cost_s)) s = astar_over(obs, pr, Side::kStraight, kInf);
    if (std::isfinite(s.cost_s)) {
      Plan chosen = to_plan(pr, s, obs, p_.capture_radius_m, in.start);
      chosen.status = escape ? Status::kEscaping : Status::kWallFollowing;
      chosen.reason = std::string("searching the ") + (side == Side::kRight ? "right" : "left") +
                      " side out to " + std::to_string(static_cast<int>(wf_leash_m_)) +
                      " m (doubling)" + (boundary_note.empty() ? "" : "; " + boundary_note);
      if (escape) prepend(chosen, *escape);
      last_side_ = chosen.side;
      return chosen;
    }
  }

  // The best path, and the best on each side of the line start-goal; ties ranked.
  const Search best = astar_over(obs, pr, Side::kStraight, kInf);
  if (!std::isfinite(best.cost_s)) {
    failed.reason = pr.c_v_mps >= pr.c_u_mps ? "no path: the current is too strong"
                                             : "no path in the current model";
    failed.graph_nodes = best.nodes;
    failed.graph_edges = best.edges;
    return failed;
  }
  std::vector<Plan> candidates{to_plan(pr, best, obs, p_.capture_radius_m, in.start)};
  const double c_best = best.cost_s;
  // The best path on the other side of the line, only as far as it could still matter: a
  // tie, or last cycle's side within the hysteresis. The best path is its own side's best.
  const Side best_side = candidates.front().side;
  if (best_side != Side::kStraight) {
    const Side other = best_side == Side::kRight ? Side::kLeft : Side::kRight;
    const double slack = std::max(p_.tie_tolerance, last_side_ == other ? p_.hysteresis : 0.0);
    const Search s = astar_over(obs, pr, other, c_best * (1.0 + slack) * (1.0 + 1e-12));
    if (std::isfinite(s.cost_s))
      candidates.push_back(to_plan(pr, s, obs, p_.capture_radius_m, in.start));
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
  if (!boundary_note.empty()) chosen.reason = boundary_note;
  if (escape) {
    chosen.status = Status::kEscaping;
    chosen.reason = "inside a C-obstacle: leaving it by the shortest way first";
    if (!std::isfinite(escape->travel_time_s)) {
      chosen.reason += " (against a current this strong the way out cannot be made good)";
    }
    prepend(chosen, *escape);
  }
  return chosen;
}

}  // namespace taut::planning

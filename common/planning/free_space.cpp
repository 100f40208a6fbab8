#include "common/planning/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace taut::planning {
namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using geometry::Box;
using geometry::Point;

namespace {
constexpr double kEps = 1e-9;

Box box_of(const Point& a, const Point& b) {
  return Box(Point(std::min(a.x(), b.x()), std::min(a.y(), b.y())),
             Point(std::max(a.x(), b.x()), std::max(a.y(), b.y())));
}
}  // namespace

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

int orient(const Point& o, const Point& a, const Point& b, double tol) {
  const double c = cross(o, a, b);
  return c > tol ? 1 : (c < -tol ? -1 : 0);
}

bool tangent(const FreeSpace::Corner& c, const Point& q) {
  const double qx = q.x() - c.p.x(), qy = q.y() - c.p.y();
  const double tol = kEps * std::max(1.0, qx * qx + qy * qy);
  const double c1 = qx * (c.prev.y() - c.p.y()) - qy * (c.prev.x() - c.p.x());
  const double c2 = qx * (c.next.y() - c.p.y()) - qy * (c.next.x() - c.p.x());
  const int s1 = c1 > tol ? 1 : (c1 < -tol ? -1 : 0), s2 = c2 > tol ? 1 : (c2 < -tol ? -1 : 0);
  return s1 * s2 >= 0;
}

FreeSpace::FreeSpace(const geometry::MultiPolygon& cb) : cb_(cb) {
  std::vector<Entry> edge_boxes, poly_boxes;
  auto add_ring = [&](const geometry::Ring& closed) {
    // Distinct consecutive vertices only (union output can repeat a point).
    std::vector<Point> r;
    for (std::size_t i = 0; i + 1 < closed.size(); ++i) {
      if (r.empty() || bg::comparable_distance(r.back(), closed[i]) > 1e-18) r.push_back(closed[i]);
    }
    while (r.size() > 1 && bg::comparable_distance(r.back(), r.front()) <= 1e-18) r.pop_back();
    const std::size_t n = r.size();
    if (n < 3) return;
    for (std::size_t i = 0; i < n; ++i) {
      const Point& p = r[i];
      const Point& prev = r[(i + n - 1) % n];
      const Point& next = r[(i + 1) % n];
      edges_.push_back({p, next});
      edge_boxes.push_back({box_of(p, next), edges_.size() - 1});
      if (cross(prev, p, next) > 0.0) corners_.push_back({p, prev, next});
    }
  };
  for (std::size_t i = 0; i < cb_.size(); ++i) {
    add_ring(cb_[i].outer());
    for (const auto& h : cb_[i].inners()) add_ring(h);
    Box b;
    bg::envelope(cb_[i], b);
    poly_boxes.push_back({b, i});
  }
  edge_tree_ = Tree(edge_boxes.begin(), edge_boxes.end());
  poly_tree_ = Tree(poly_boxes.begin(), poly_boxes.end());
}

std::vector<Point> FreeSpace::vertices() const {
  std::vector<Point> out;
  for (const auto& e : edges_) out.push_back(e.a);
  return out;
}

bool FreeSpace::strictly_inside(const Point& p, double tol) const {
  hits_.clear();
  poly_tree_.query(bgi::intersects(p), std::back_inserter(hits_));
  for (const auto& h : hits_) {
    const geometry::Polygon& poly = cb_[h.second];
    if (!bg::within(p, poly)) continue;
    double d = std::numeric_limits<double>::infinity();
    auto ring_distance = [&](const geometry::Ring& r) {
      const geometry::Linestring ls(r.begin(), r.end());
      d = std::min(d, static_cast<double>(bg::distance(p, ls)));
    };
    ring_distance(poly.outer());
    for (const auto& hole : poly.inners()) ring_distance(hole);
    if (d > tol) return true;
  }
  return false;
}

bool FreeSpace::on_boundary(const Point& p, double tol) const {
  const Box q(Point(p.x() - tol, p.y() - tol), Point(p.x() + tol, p.y() + tol));
  hits_.clear();
  edge_tree_.query(bgi::intersects(q), std::back_inserter(hits_));
  for (const auto& h : hits_) {
    const Edge& e = edges_[h.second];
    if (bg::distance(p, geometry::Segment(e.a, e.b)) <= tol) return true;
  }
  return false;
}

bool FreeSpace::enters(const Point& a, const Point& b) const {
  const double len = bg::distance(a, b);
  const double tol = kEps * std::max(1.0, len * len);  // points on the segment's own line
  std::vector<double> cuts{0.0, 1.0};
  hits_.clear();
  // The segment itself as the predicate: a long diagonal's box would hold many more edges.
  edge_tree_.query(bgi::intersects(geometry::Segment(a, b)), std::back_inserter(hits_));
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

}  // namespace taut::planning

#include "common/geometry/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace taut::geometry {
namespace {

Ring ring_from(const std::vector<std::array<double, 2>>& pts) {
  Ring r;
  for (const auto& p : pts) r.emplace_back(p[0], p[1]);
  return r;
}

}  // namespace

double signed_area(const std::vector<std::array<double, 2>>& pts) {
  double a = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % pts.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

Polygon make_polygon(const std::vector<std::array<double, 2>>& outer,
                     const std::vector<std::vector<std::array<double, 2>>>& holes) {
  Polygon p;
  p.outer() = ring_from(outer);
  for (const auto& h : holes) p.inners().push_back(ring_from(h));
  bg::correct(p);
  return p;
}

Polygon polygon_from_points(const std::vector<Point>& outer) {
  Polygon p;
  p.outer().assign(outer.begin(), outer.end());
  bg::correct(p);
  return p;
}

bool first_crossing(const std::vector<std::array<double, 2>>& pts, Crossing& out) {
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Segment a({pts[i][0], pts[i][1]}, {pts[(i + 1) % n][0], pts[(i + 1) % n][1]});
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      const Segment b({pts[j][0], pts[j][1]}, {pts[(j + 1) % n][0], pts[(j + 1) % n][1]});
      std::vector<Point> ip;
      bg::intersection(a, b, ip);
      if (!ip.empty()) {
        out = {i, j, ip.front()};
        return true;
      }
    }
  }
  return false;
}

std::string validity_problem(const Polygon& p) {
  std::string why;
  if (bg::is_valid(p, why)) return "";
  return why;
}

std::string validity_problem(const MultiPolygon& mp) {
  std::string why;
  if (bg::is_valid(mp, why)) return "";
  return why;
}

MultiPolygon grow(const MultiPolygon& shapes, double d, const GrowOptions& o) {
  if (shapes.empty()) return {};
  const int n = std::max(8, o.points_per_circle);
  // The buffer's arcs are chords of a circle of the given radius; lifting the radius by
  // 1/cos(pi/n) puts every chord outside the circle of radius d.
  const double r = d / std::cos(std::numbers::pi / n);
  namespace bs = bg::strategy::buffer;
  MultiPolygon out;
  bg::buffer(shapes, out, bs::distance_symmetric<double>(r), bs::side_straight(),
             bs::join_round(static_cast<std::size_t>(n)),
             bs::end_round(static_cast<std::size_t>(n)),
             bs::point_circle(static_cast<std::size_t>(n)));
  if (o.simplify_m > 0.0) {
    // Douglas-Peucker moves the boundary inward by at most the tolerance: grow by that much
    // more, then simplify, and the result still holds every point within d.
    MultiPolygon wider;
    bg::buffer(shapes, wider, bs::distance_symmetric<double>(r + o.simplify_m), bs::side_straight(),
               bs::join_round(static_cast<std::size_t>(n)),
               bs::end_round(static_cast<std::size_t>(n)),
               bs::point_circle(static_cast<std::size_t>(n)));
    MultiPolygon simple = simplify(wider, o.simplify_m);
    if (validity_problem(simple).empty()) out = std::move(simple);
  }
  bg::correct(out);
  return out;
}

MultiPolygon grow(const Polygon& shape, double d, const GrowOptions& o) {
  MultiPolygon mp;
  mp.push_back(shape);
  return grow(mp, d, o);
}

MultiPolygon unite(const MultiPolygon& a, const MultiPolygon& b) {
  MultiPolygon out;
  bg::union_(a, b, out);
  bg::correct(out);
  return out;
}

MultiPolygon unite(const std::vector<Polygon>& shapes) {
  MultiPolygon acc;
  for (const auto& s : shapes) {
    MultiPolygon one;
    one.push_back(s);
    acc = acc.empty() ? one : unite(acc, one);
  }
  return acc;
}

Polygon simplify(const Polygon& p, double tol) {
  if (tol <= 0.0) return p;
  Polygon out;
  bg::simplify(p, out, tol);
  bg::correct(out);
  if (!validity_problem(out).empty() || bg::num_points(out.outer()) < 4) return p;
  return out;
}

MultiPolygon simplify(const MultiPolygon& mp, double tol) {
  MultiPolygon out;
  for (const auto& p : mp) out.push_back(simplify(p, tol));
  if (!validity_problem(out).empty()) return mp;
  return out;
}

std::size_t vertex_count(const Polygon& p) {
  std::size_t n = p.outer().empty() ? 0 : p.outer().size() - 1;
  for (const auto& h : p.inners()) n += h.empty() ? 0 : h.size() - 1;
  return n;
}

std::size_t vertex_count(const MultiPolygon& mp) {
  std::size_t n = 0;
  for (const auto& p : mp) n += vertex_count(p);
  return n;
}

namespace {
void sample_ring(const Ring& r, double step, std::vector<Point>& out) {
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const Point& a = r[i];
    const Point& b = r[i + 1];
    const double len = bg::distance(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      out.emplace_back(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
    }
  }
}
}  // namespace

std::vector<Point> sample_boundary(const Polygon& p, double step) {
  std::vector<Point> out;
  sample_ring(p.outer(), step, out);
  for (const auto& h : p.inners()) sample_ring(h, step, out);
  return out;
}

double distance(const Point& q, const MultiPolygon& mp) {
  if (mp.empty()) return std::numeric_limits<double>::infinity();
  return bg::distance(q, mp);
}

Polygon sector(const Point& o, double psi, double half_fov, double r0, double r1, int arc_points) {
  std::vector<Point> pts;
  const int n = std::max(2, arc_points);
  for (int i = 0; i < n; ++i) {
    const double a = psi - half_fov + 2.0 * half_fov * i / (n - 1);
    pts.emplace_back(o.x() + r1 * std::cos(a), o.y() + r1 * std::sin(a));
  }
  if (r0 > 0.0) {
    for (int i = n - 1; i >= 0; --i) {
      const double a = psi - half_fov + 2.0 * half_fov * i / (n - 1);
      pts.emplace_back(o.x() + r0 * std::cos(a), o.y() + r0 * std::sin(a));
    }
  } else {
    pts.push_back(o);
  }
  return polygon_from_points(pts);
}

}  // namespace taut::geometry

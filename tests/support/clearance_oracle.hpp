#pragma once
// An independent check of clearance: how near a path comes to obstacles, with plain geometry
// on plain arrays (no Boost.Geometry, nothing of common/). Written apart from the planner and
// the growth it checks, so that a fault there cannot hide here (conventions, habit 15).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace taut::oracle {

using Pt = std::array<double, 2>;
// An obstacle: its rings (the first the outline, the others holes), open, any orientation.
using Shape = std::vector<std::vector<Pt>>;

inline double point_segment(const Pt& p, const Pt& a, const Pt& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

inline double orient(const Pt& o, const Pt& a, const Pt& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Segments that properly cross (each one's ends strictly on both sides of the other).
inline bool cross(const Pt& a, const Pt& b, const Pt& c, const Pt& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

inline double segment_segment(const Pt& a, const Pt& b, const Pt& c, const Pt& d) {
  if (cross(a, b, c, d)) return 0.0;
  return std::min({point_segment(a, c, d), point_segment(b, c, d), point_segment(c, a, b),
                   point_segment(d, a, b)});
}

// Even-odd rule over every ring: inside the outline and outside its holes.
inline bool inside(const Pt& p, const Shape& s) {
  bool in = false;
  for (const auto& r : s) {
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
      const Pt &u = r[i], &v = r[j];
      if ((u[1] > p[1]) != (v[1] > p[1]) &&
          p[0] < (v[0] - u[0]) * (p[1] - u[1]) / (v[1] - u[1]) + u[0])
        in = !in;
    }
  }
  return in;
}

// The least distance from segment a-b to the shape (0 when it touches or enters it).
inline double segment_shape(const Pt& a, const Pt& b, const Shape& s) {
  if (inside(a, s) || inside(b, s)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const auto& r : s) {
    for (std::size_t i = 0; i < r.size(); ++i)
      best = std::min(best, segment_segment(a, b, r[i], r[(i + 1) % r.size()]));
  }
  return best;
}

inline double point_shape(const Pt& p, const Shape& s) { return segment_shape(p, p, s); }

struct Closest {
  double distance_m = std::numeric_limits<double>::infinity();
  std::size_t segment = 0, shape = 0;
};

// The nearest a path (its vertices in order) comes to any of the shapes.
inline Closest path_clearance(const std::vector<Pt>& path, const std::vector<Shape>& shapes) {
  Closest c;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const double d = segment_shape(path[i], path[i + 1], shapes[k]);
      if (d < c.distance_m) c = {d, i, k};
    }
  }
  if (path.size() == 1) {
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const double d = point_shape(path[0], shapes[k]);
      if (d < c.distance_m) c = {d, 0, k};
    }
  }
  return c;
}

}  // namespace taut::oracle

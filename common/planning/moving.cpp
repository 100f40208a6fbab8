#include "common/planning/moving.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

double required_distance(const MovingObstacle& o, double d_c, double t_s, const MovingParams& p) {
  return d_c +
         p.uncertainty_k * (o.position_sigma_m + o.velocity_sigma_mps * std::abs(t_s - o.stamp_s));
}

double closest_approach(const MovingObstacle& o, const Point& a, const Point& b, double t0_s,
                        double t1_s) {
  // The vehicle relative to the obstacle's outline as stamped.
  const auto relative = [&](const Point& q, double t) {
    const double dt = t - o.stamp_s;
    return Point(q.x() - o.velocity_mps[0] * dt, q.y() - o.velocity_mps[1] * dt);
  };
  const geometry::Segment s(relative(a, t0_s), relative(b, t1_s));
  return bg::distance(s, o.shape);
}

namespace {
// A lower bound of closest_approach: the gap between the boxes of the relative segment and of
// the outline (the broad phase; exact geometry only where the boxes come within `need`).
bool boxes_apart(const MovingObstacle& o, const Point& a, const Point& b, double t0_s, double t1_s,
                 double need) {
  const double d0 = t0_s - o.stamp_s, d1 = t1_s - o.stamp_s;
  const double an = a.x() - o.velocity_mps[0] * d0, ae = a.y() - o.velocity_mps[1] * d0;
  const double bn = b.x() - o.velocity_mps[0] * d1, be = b.y() - o.velocity_mps[1] * d1;
  double n0 = std::numeric_limits<double>::infinity(), n1 = -n0, e0 = n0, e1 = -n0;
  for (const Point& q : o.shape.outer()) {
    n0 = std::min(n0, q.x()), n1 = std::max(n1, q.x());
    e0 = std::min(e0, q.y()), e1 = std::max(e1, q.y());
  }
  const double gn = std::max({n0 - std::max(an, bn), std::min(an, bn) - n1, 0.0});
  const double ge = std::max({e0 - std::max(ae, be), std::min(ae, be) - e1, 0.0});
  return gn * gn + ge * ge >= need * need;
}
}  // namespace

bool leg_clear(const std::vector<MovingObstacle>& moving, const Point& a, const Point& b,
               double t0_s, double t1_s, double d_c, const MovingParams& p,
               std::size_t* first_conflict, double until_s) {
  if (!(t0_s < until_s) && t1_s > t0_s) return true;  // all of it beyond the horizon
  if (t1_s > until_s) {                               // only its part within the horizon
    const double f = (until_s - t0_s) / (t1_s - t0_s);
    const Point end(a.x() + f * (b.x() - a.x()), a.y() + f * (b.y() - a.y()));
    return leg_clear(moving, a, end, t0_s, until_s, d_c, p, first_conflict);
  }
  // The last conflict first: a slower try of the same leg most often fails on it again.
  const std::size_t n = moving.size();
  const std::size_t first = first_conflict && *first_conflict < n ? *first_conflict : 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = (first + k) % n;
    const auto& o = moving[i];
    const double need =
        std::max(required_distance(o, d_c, t0_s, p), required_distance(o, d_c, t1_s, p));
    if (boxes_apart(o, a, b, t0_s, t1_s, need)) continue;
    if (closest_approach(o, a, b, t0_s, t1_s) < need) {
      if (first_conflict) *first_conflict = i;
      return false;
    }
  }
  return true;
}

double water_speed_for(const Point& a, const Point& b, double duration_s, double c_v_mps,
                       double psi_c_rad) {
  const double len = bg::distance(a, b);
  if (!(len > 0.0) || !(duration_s > 0.0)) return std::numeric_limits<double>::infinity();
  const double g = len / duration_s;
  // Through water = over ground - current.
  const double wn = g * (b.x() - a.x()) / len - c_v_mps * std::cos(psi_c_rad);
  const double we = g * (b.y() - a.y()) / len - c_v_mps * std::sin(psi_c_rad);
  return std::hypot(wn, we);
}

std::optional<double> clear_duration(const std::vector<MovingObstacle>& moving, const Point& a,
                                     const Point& b, double t0_s, double fastest_s, double d_c,
                                     double c_u_mps, double c_v_mps, double psi_c_rad,
                                     const MovingParams& p, double until_s) {
  if (!std::isfinite(fastest_s)) return std::nullopt;
  std::size_t conflict = moving.size();
  if (leg_clear(moving, a, b, t0_s, t0_s + fastest_s, d_c, p, &conflict, until_s)) return fastest_s;
  if (!(p.slow_step > 0.0) || !(fastest_s > 0.0)) return std::nullopt;
  // Slower: the through-water speed falls as the leg lengthens, until min_speed_mps, or rises
  // again once the current carries the vehicle faster than asked (a following current).
  for (int i = 1; i <= 1000; ++i) {
    const double d = fastest_s * (1.0 + p.slow_step * i);
    const double w = water_speed_for(a, b, d, c_v_mps, psi_c_rad);
    if (w < p.min_speed_mps || w > c_u_mps * (1.0 + 1e-9)) break;
    if (leg_clear(moving, a, b, t0_s, t0_s + d, d_c, p, &conflict, until_s)) return d;
  }
  return std::nullopt;
}

std::vector<Point> pass_waypoints(const std::vector<MovingObstacle>& moving, const Point& start,
                                  const Point& goal, double now_s, double ground_speed_mps,
                                  double d_c, const MovingParams& p, double margin_m) {
  std::vector<Point> out;
  const double len = bg::distance(start, goal);
  const double gs = std::max(ground_speed_mps, 0.1);
  const double vn = len > 0 ? gs * (goal.x() - start.x()) / len : 0.0;
  const double ve = len > 0 ? gs * (goal.y() - start.y()) / len : 0.0;
  const double horizon = len / gs;
  for (const auto& o : moving) {
    Point c;
    bg::centroid(o.shape, c);
    // The obstacle's centre relative to the vehicle, at now_s, and their relative velocity.
    const double dt0 = now_s - o.stamp_s;
    const double rn = c.x() + o.velocity_mps[0] * dt0 - start.x();
    const double re = c.y() + o.velocity_mps[1] * dt0 - start.y();
    const double wn = o.velocity_mps[0] - vn, we = o.velocity_mps[1] - ve;
    const double w2 = wn * wn + we * we;
    double tc = w2 > 0 ? -(rn * wn + re * we) / w2 : 0.0;  // time of closest approach from now
    tc = std::clamp(tc, 0.0, horizon);
    for (const double f : {1.0, 0.75, 1.25}) {
      if (f * tc > p.horizon_s) continue;  // no prediction that far ahead
      const double t = now_s + f * tc;
      const double r = required_distance(o, d_c, t, p) + margin_m;
      const double dn = o.velocity_mps[0] * (t - o.stamp_s);
      const double de = o.velocity_mps[1] * (t - o.stamp_s);
      const auto& ring = o.shape.outer();
      for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
        // Out from the vertex along its bisector far enough that both edges keep r (at most
        // r / sin(45 deg) for a right angle; a sharper vertex goes by its two edges' normals).
        const Point& q = ring[i];
        const Point& prev = ring[i == 0 ? ring.size() - 2 : i - 1];
        const Point& next = ring[i + 1];
        auto unit = [](double x, double y) {
          const double n = std::hypot(x, y);
          return n > 0 ? std::array<double, 2>{x / n, y / n} : std::array<double, 2>{0, 0};
        };
        const auto a = unit(q.x() - prev.x(), q.y() - prev.y());
        const auto b = unit(q.x() - next.x(), q.y() - next.y());
        const auto bis = unit(a[0] + b[0], a[1] + b[1]);
        const double half = std::acos(std::clamp(-(a[0] * b[0] + a[1] * b[1]), -1.0, 1.0)) / 2;
        const double s = std::max(std::cos(half), 0.2);  // the edges' angle to the bisector
        out.emplace_back(q.x() + dn + bis[0] * r / s, q.y() + de + bis[1] * r / s);
      }
    }
  }
  return out;
}

}  // namespace taut::planning

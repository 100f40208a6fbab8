#include "common/planning/turns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include "common/vehicle/velocity_triangle.hpp"

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

namespace {

double segment_distance(const Point& q, const Point& a, const Point& b) {
  const double ex = b.x() - a.x(), ey = b.y() - a.y();
  const double len2 = ex * ex + ey * ey;
  double f = len2 > 0 ? ((q.x() - a.x()) * ex + (q.y() - a.y()) * ey) / len2 : 0.0;
  f = std::clamp(f, 0.0, 1.0);
  return std::hypot(q.x() - (a.x() + f * ex), q.y() - (a.y() + f * ey));
}

// The C-obstacles with their envelopes, for many depth queries in one cycle.
struct Obstacles {
  explicit Obstacles(const geometry::MultiPolygon& shapes) : cb(shapes) {
    for (const auto& p : cb) {
      geometry::Box b;
      bg::envelope(p, b);
      boxes.push_back(b);
    }
  }
  double depth(const Point& q) const {
    double d = 0;
    for (std::size_t i = 0; i < cb.size(); ++i) {
      const auto& b = boxes[i];
      if (q.x() < b.min_corner().x() || q.x() > b.max_corner().x() || q.y() < b.min_corner().y() ||
          q.y() > b.max_corner().y() || !bg::covered_by(q, cb[i])) {
        continue;
      }
      double nearest = std::numeric_limits<double>::infinity();
      const auto& ring = cb[i].outer();
      for (std::size_t k = 0; k + 1 < ring.size(); ++k)
        nearest = std::min(nearest, segment_distance(q, ring[k], ring[k + 1]));
      d = std::max(d, nearest);
    }
    return d;
  }
  const geometry::MultiPolygon& cb;
  std::vector<geometry::Box> boxes;
};

struct Turn {
  Point at;
  double course_rad = 0;  // the course flown into it
  double angle_rad = 0;   // signed: positive to starboard (clockwise)
  double distance_m = 0;  // along the path from the vehicle
};

class Flight {
 public:
  Flight(const Problem& pr, const TurnLimits& lim, const Obstacles& obs)
      : lim_(lim),
        obs_(obs),
        cn_(pr.c_v_mps * std::cos(pr.psi_c_rad)),
        ce_(pr.c_v_mps * std::sin(pr.psi_c_rad)),
        cv_(pr.c_v_mps),
        psi_c_(pr.psi_c_rad) {}

  double radius(double u) const {
    return std::max(lim_.full_rudder_radius_m, u / lim_.turn_rate_max_radps);
  }
  double heading(double course, double u) const {
    return vehicle::heading_for_course(course, u, cv_, psi_c_).heading_rad;
  }

  // How deep into CB the turn reaches, entered at u_start, the speed coasting down to u
  // (quadratic drag: du/dt = -u^2 / L) and no lower; with `hold`, straight on until slowed,
  // then the lag straight on, then the turn at the full rate for the speed of the moment.
  // Stops once deeper than `stop_at`; +inf if the turn never finishes.
  double reach(const Turn& t, double u, double u_start, bool hold,
               double stop_at = std::numeric_limits<double>::infinity()) const {
    double x = t.at.x(), y = t.at.y(), speed = std::max(u, u_start);
    // Heading through the water, which with the current makes good the course (eq. 7);
    // the turn ends at the heading for the course out.
    double psi = heading(t.course_rad, speed);
    double to_turn = vehicle::wrap_angle(heading(t.course_rad + t.angle_rad, u) - psi);
    if (to_turn * t.angle_rad < 0) to_turn += std::copysign(2.0 * std::numbers::pi, t.angle_rad);
    double turned = 0, lag_left = lim_.lag_s, deepest = 0;
    for (int step = 0; step < 20000; ++step) {
      if (turned >= std::abs(to_turn)) return deepest;
      const double dt = std::min(0.5, 0.25 / speed);  // steps of 0.25 m at most
      const bool slowing = speed > u + 0.02;
      if (hold && slowing) {
        // straight on
      } else if (lag_left > 0) {
        lag_left -= dt;
      } else {
        const double d = std::min(std::abs(to_turn) - turned, speed / radius(speed) * dt);
        turned += d;
        psi += std::copysign(d, to_turn);
      }
      x += (speed * std::cos(psi) + cn_) * dt;
      y += (speed * std::sin(psi) + ce_) * dt;
      if (slowing) speed = std::max(u, speed - speed * speed / lim_.coast_length_m * dt);
      deepest = std::max(deepest, obs_.depth(Point(x, y)));
      if (deepest > stop_at) return deepest;
    }
    return std::numeric_limits<double>::infinity();  // never finished
  }

  // Whether the turn stays within the margin of CB (or no deeper than it starts, plus a
  // hair, when it starts inside).
  bool fits(const Turn& t, double u, double u_start, bool hold) const {
    const double allowed = std::max(lim_.margin_m, obs_.depth(t.at) + 0.05);
    return reach(t, u, u_start, hold, allowed) <= allowed;
  }

  // The fastest speed in [lo, hi] at which the turn fits (0.05 m/s resolution); 0 if none.
  double fastest(const Turn& t, double lo, double hi, double u_start = 0, bool hold = false) const {
    if (fits(t, hi, u_start, hold)) return hi;
    if (!fits(t, lo, u_start, hold)) return 0.0;
    while (hi - lo > 0.05) {
      const double mid = 0.5 * (lo + hi);
      (fits(t, mid, u_start, hold) ? lo : hi) = mid;
    }
    return lo;
  }

 private:
  const TurnLimits& lim_;
  const Obstacles& obs_;
  double cn_, ce_, cv_, psi_c_;
};

double direction(const Segment& s) {
  return std::atan2(s.end.y() - s.start.y(), s.end.x() - s.start.x());
}

}  // namespace

double depth_in(const geometry::MultiPolygon& cb, const Point& q) { return Obstacles(cb).depth(q); }

TurnCommand fly_turns(const Plan& plan, const Problem& pr, double course_now, double speed_now,
                      const TurnLimits& lim) {
  TurnCommand out;
  out.speed_mps = pr.c_u_mps;
  out.course_rad = plan.first_heading_rad;
  if (plan.segments.empty()) return out;
  const Obstacles obs(pr.cb);
  const Flight flight(pr, lim, obs);
  const double top = pr.c_u_mps;
  const double slowest = std::min(top, lim.min_speed_mps);
  // Coasting with quadratic drag, u falls by e every coast_length: a turn at distance s
  // needing u_k allows u_k exp(s / L) now. Turns farther than the slowing from top speed to
  // the slowest cannot bind.
  const double reach = std::min(lim.lookahead_m, lim.coast_length_m * std::log(top / slowest));

  std::vector<Turn> turns;
  turns.push_back({plan.segments.front().start, course_now,
                   vehicle::wrap_angle(plan.first_heading_rad - course_now), 0.0});
  // The path's corners. A chain of corners the same way, each within a turning radius of
  // the last (a C-obstacle's rounded cap: 22.5 deg every few metres), is one turn. Segments
  // shorter than half a metre have no direction to speak of.
  const double chain_m = flight.radius(top);
  double along = 0, last_corner = -1e9;
  int last_sign = 0;
  std::size_t from = 0;  // the segment the path is flown along into the next corner
  while (from < plan.segments.size() && plan.segments[from].length_m < 0.5) ++from;
  for (std::size_t i = from + 1; i < plan.segments.size(); ++i) {
    along += plan.segments[i - 1].length_m;
    if (along > reach) break;
    if (plan.segments[i].length_m < 0.5) continue;
    const double in = direction(plan.segments[from]), next = direction(plan.segments[i]);
    const double angle = vehicle::wrap_angle(next - in);
    const int sign = angle > 0 ? 1 : -1;
    if (turns.size() > 1 && sign == last_sign && along - last_corner <= chain_m) {
      turns.back().angle_rad += angle;
    } else {
      turns.push_back({plan.segments[i].start, in, angle, along});
    }
    last_sign = sign;
    last_corner = along;
    from = i;
  }
  constexpr double kSmall = 10.0 * std::numbers::pi / 180.0;
  double now_limit = top;
  double first_fit = top;  // the turn asked now (0: fits at no speed)
  for (std::size_t k = 0; k < turns.size(); ++k) {
    const Turn& t = turns[k];
    if (std::abs(t.angle_rad) < kSmall) continue;
    const double slack = std::exp(t.distance_m / lim.coast_length_m);
    if (slowest * slack >= now_limit) continue;  // cannot bind any more
    // The turn asked now is entered at the present speed, slowing while it turns.
    double u = flight.fastest(t, slowest, top, k == 0 ? speed_now : 0.0);
    if (k == 0) first_fit = u;
    if (u <= 0.0) {
      out.fits = false;
      u = slowest;
    }
    now_limit = std::min(now_limit, u * slack);
  }
  out.speed_mps = std::max(slowest, std::min(top, now_limit));

  // The turn asked for now, if it fits at no speed turning at once: slow on the course
  // first, else the long way round, else at the slowest.
  const Turn& now = turns.front();
  const double deg = 180.0 / std::numbers::pi;
  char b[240];
  if (std::abs(now.angle_rad) >= kSmall && first_fit <= 0.0) {
    Turn other = now;
    other.angle_rad = now.angle_rad - std::copysign(2.0 * std::numbers::pi, now.angle_rad);
    double u = 0;
    if ((u = flight.fastest(now, slowest, top, speed_now, true)) > 0.0) {
      out.holding = true;
      out.course_rad = course_now;
      std::snprintf(b, sizeof b, "slowing from %.2f to %.2f m/s on course before a %.0f deg turn",
                    speed_now, u, std::abs(now.angle_rad) * deg);
    } else if ((u = flight.fastest(other, slowest, top, speed_now)) > 0.0) {
      out.long_way = true;
      out.course_rad =
          vehicle::wrap_angle(course_now + std::copysign(0.5 * std::numbers::pi, other.angle_rad));
      std::snprintf(b, sizeof b,
                    "a %.0f deg turn fits only the long way round: %.0f deg at %.2f m/s",
                    std::abs(now.angle_rad) * deg, std::abs(other.angle_rad) * deg, u);
    } else {
      // Neither way fits: the way that reaches less deep into CB (a reversal begun heading
      // toward a wall is turned away from it, the long way, not into it).
      u = slowest;
      const double short_m = flight.reach(now, u, speed_now, false);
      const double long_m = flight.reach(other, u, speed_now, false);
      out.long_way = long_m < short_m;
      if (out.long_way)
        out.course_rad = vehicle::wrap_angle(
            course_now + std::copysign(0.5 * std::numbers::pi, other.angle_rad));
      std::snprintf(b, sizeof b,
                    "a %.0f deg turn fits at no speed either way: flown at %.2f m/s, the slowest, "
                    "%s (%.2f m into the C-obstacles; %.2f m the other way)",
                    std::abs(now.angle_rad) * deg, u,
                    out.long_way ? "the long way round" : "the short way",
                    std::min(short_m, long_m), std::max(short_m, long_m));
    }
    out.speed_mps = std::min(out.speed_mps, u);
    out.note = b;
    // The autopilot turns its heading the shorter way to the heading for the course asked
    // (eq. 7); under a current that can be the other way from the turn chosen here. Then
    // the course asked is a quarter turn the way chosen, until the rest is the shorter way.
    const double way = out.long_way ? other.angle_rad : now.angle_rad;
    const double swing = vehicle::wrap_angle(flight.heading(out.course_rad, out.speed_mps) -
                                             flight.heading(course_now, out.speed_mps));
    if (!out.holding && swing * way < 0) {
      out.course_rad = vehicle::wrap_angle(course_now + std::copysign(0.5 * std::numbers::pi, way));
      out.note += "; a quarter turn at a time, so that the heading turns that way";
    }
  } else if (out.speed_mps < top - 1e-9) {
    std::snprintf(b, sizeof b, "%.2f m/s so that the turns ahead fit within the clearance%s",
                  out.speed_mps, out.fits ? "" : " (one fits at no speed)");
    out.note = b;
  }
  return out;
}

}  // namespace taut::planning

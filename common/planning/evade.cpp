#include "common/planning/evade.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "common/planning/clearance_guard.hpp"

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

namespace {
constexpr double kPi = 3.14159265358979323846;

double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * kPi)); }

struct Candidate {
  Point end;
  // margin: over the whole leg; out: evade_out_s along it (both less the distance required).
  double margin = 0, out = 0, course_rad = 0, speed_mps = 0;
  std::size_t worst = 0;
};
}  // namespace

double moving_margin(const Problem& pr, const Point& end, double duration_s, std::size_t* worst,
                     bool at_end_only) {
  double best = std::numeric_limits<double>::infinity();
  const double t1 = pr.now_s + duration_s;
  for (std::size_t i = 0; i < pr.moving.size(); ++i) {
    const auto& o = pr.moving[i];
    const double d = at_end_only ? closest_approach(o, end, end, t1, t1)
                                 : closest_approach(o, pr.start, end, pr.now_s, t1);
    const double m = d - required_distance(o, pr.clearance_m + pr.moving_params.plan_margin_m, t1,
                                           pr.moving_params);
    if (m < best) {
      best = m;
      if (worst) *worst = i;
    }
  }
  return best;
}

std::optional<Plan> evade(const Problem& pr, const FreeSpace& space,
                          std::optional<double> reference_rad) {
  if (pr.moving.empty()) return std::nullopt;
  const MovingParams& mp = pr.moving_params;
  const double horizon = mp.evade_horizon_s;
  const double cn = pr.c_v_mps * std::cos(pr.psi_c_rad), ce = pr.c_v_mps * std::sin(pr.psi_c_rad);
  const auto leg_to = [&](double vn, double ve) {
    return Point(pr.start.x() + vn * horizon, pr.start.y() + ve * horizon);
  };
  // A leg that comes nearer a static obstacle than every path may is no candidate.
  const bool inside = space.strictly_inside(pr.start);
  const auto statically_clear = [&](const Point& end) {
    Plan leg;
    Segment s;
    s.start = pr.start;
    s.end = end;
    leg.segments.push_back(s);
    if (!pr.obstacles.empty()) return check_clearance(leg, pr.obstacles, pr.clearance_m).ok;
    return inside || !space.enters(pr.start, end);
  };

  // Out: where the leg has the vehicle evade_out_s from now, against the distance required.
  const double out_s = std::min(mp.evade_out_s, horizon);
  const auto out_margin = [&](const Point& end) {
    const double f = horizon > 0 ? out_s / horizon : 0.0;
    const Point at(pr.start.x() + f * (end.x() - pr.start.x()),
                   pr.start.y() + f * (end.y() - pr.start.y()));
    return moving_margin(pr, at, out_s, nullptr, true);
  };
  std::vector<Candidate> candidates;
  Candidate drift;
  drift.end = leg_to(cn, ce);
  drift.margin = moving_margin(pr, drift.end, horizon, &drift.worst);
  drift.out = out_margin(drift.end);
  drift.course_rad = std::atan2(ce, cn);
  if (drift.margin >= 0.0) return std::nullopt;  // stopping keeps clear: NO_PATH stands
  candidates.push_back(drift);
  const int steps = std::max(4, static_cast<int>(std::lround(360.0 / mp.evade_step_deg)));
  for (int k = 0; k < steps; ++k) {
    const double psi = 2.0 * kPi * k / steps;
    const double vn = pr.c_u_mps * std::cos(psi) + cn, ve = pr.c_u_mps * std::sin(psi) + ce;
    Candidate c;
    c.end = leg_to(vn, ve);
    if (!statically_clear(c.end)) continue;
    c.margin = moving_margin(pr, c.end, horizon, &c.worst);
    c.out = out_margin(c.end);
    c.course_rad = std::atan2(ve, vn);
    c.speed_mps = pr.c_u_mps;
    candidates.push_back(c);
  }
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) best = std::max(best, c.margin);
  const double accept = best >= 0.0 ? 0.0 : best - mp.evade_tie_m;
  // Among those accepted, the ones that are outside every required distance evade_out_s from
  // now (all of them when some keep clear throughout); if none is, the one farthest out then.
  bool any_out = false;
  double best_out = -std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) {
    if (c.margin < accept) continue;
    any_out = any_out || c.out >= 0.0;
    best_out = std::max(best_out, c.out);
  }
  const double goal_rad = std::atan2(pr.goal.y() - pr.start.y(), pr.goal.x() - pr.start.x());
  const double ref = reference_rad.value_or(goal_rad);
  const Candidate* chosen = nullptr;
  for (const auto& c : candidates) {
    if (c.margin < accept || (any_out ? c.out < 0.0 : c.out < best_out)) continue;
    if (!chosen || angle_between(c.course_rad, ref) < angle_between(chosen->course_rad, ref))
      chosen = &c;
  }
  // The drift is always a candidate, so one is chosen.
  const auto& o = pr.moving[chosen->worst];
  const double now_m = closest_approach(o, pr.start, pr.start, pr.now_s, pr.now_s);
  const double need =
      required_distance(o, pr.clearance_m + mp.plan_margin_m, pr.now_s + horizon, mp);
  char why[240];
  std::snprintf(why, sizeof why,
                "no path keeps clear of moving obstacle %zu (%.1f m away now, %.1f m required; "
                "stopping would come within %.1f m in %.0f s): ",
                chosen->worst, now_m, need, need + drift.margin, horizon);
  Plan p;
  p.evasion = true;
  if (chosen->speed_mps == 0.0) {
    p.status = Status::kNoPath;
    p.reason = std::string(why) + "stopping comes off best";
    return p;
  }
  char how[96];
  std::snprintf(how, sizeof how, "evading on course %.0f deg (%s, %.1f m margin over %.0f s)",
                std::fmod(chosen->course_rad * 180.0 / kPi + 360.0, 360.0),
                chosen->margin >= 0.0 ? "clear" : "the least bad", chosen->margin, horizon);
  p.status = Status::kEscaping;
  p.reason = std::string(why) + how;
  Segment s;
  s.start = pr.start;
  s.end = chosen->end;
  s.length_m = bg::distance(s.start, s.end);
  s.travel_time_s = horizon;
  s.speed_mps = chosen->speed_mps;
  p.segments.push_back(s);
  p.cost_s = horizon;
  p.length_m = s.length_m;
  p.first_heading_rad = chosen->course_rad;
  return p;
}

}  // namespace taut::planning

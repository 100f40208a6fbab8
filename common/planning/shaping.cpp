#include "common/planning/shaping.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/planning/search.hpp"

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

Plan to_plan(const Problem& pr, const Search& s, const FreeSpace& space, double capture_radius_m,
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
    seg.speed_mps = pr.c_u_mps;
    if (i < s.leg_s.size() && s.leg_s[i] > seg.travel_time_s) {  // slowed for a moving obstacle
      seg.travel_time_s = s.leg_s[i];
      seg.speed_mps =
          water_speed_for(seg.start, seg.end, seg.travel_time_s, pr.c_v_mps, pr.psi_c_rad);
    }
    // Along an obstacle: the segment lies on CB's boundary (its middle does).
    const Point mid((seg.start.x() + seg.end.x()) / 2, (seg.start.y() + seg.end.y()) / 2);
    seg.along_obstacle = space.on_boundary(mid, 1e-6) && space.on_boundary(seg.start, 1e-6) &&
                         space.on_boundary(seg.end, 1e-6);
    geometry::Linestring ls{seg.start, seg.end};
    // Piece by piece: the modeller's known area comes as tiles that share borders.
    double inside = 0;
    for (const auto& piece : pr.known_area) {
      bg::model::multi_linestring<geometry::Linestring> in;
      bg::intersection(ls, piece, in);
      inside += static_cast<double>(bg::length(in));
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
  const double scale = 1e-9 * std::max(1.0, bg::comparable_distance(pr.start, pr.goal));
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

void prepend(Plan& p, const Segment& leg) {
  p.segments.insert(p.segments.begin(), leg);
  p.cost_s += leg.travel_time_s;
  p.length_m += leg.length_m;
  p.first_heading_rad = std::atan2(leg.end.y() - leg.start.y(), leg.end.x() - leg.start.x());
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

}  // namespace taut::planning

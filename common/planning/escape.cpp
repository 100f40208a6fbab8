#include "common/planning/escape.hpp"

#include <algorithm>
#include <cmath>

#include "common/planning/search.hpp"

namespace taut::planning {
namespace bg = boost::geometry;
using geometry::Point;

Exit find_exit(const FreeSpace& space, const Problem& pr, const PlannerParams& p) {
  Exit out;
  out.from = pr.start;
  if (!space.strictly_inside(pr.start)) return out;
  struct Candidate {
    double d;
    Point on, at;  // the boundary point, and the escape leg's end beyond it
  };
  std::vector<Candidate> exits;
  for (const auto& e : space.edges()) {
    const double ex = e.b.x() - e.a.x(), ey = e.b.y() - e.a.y();
    const double l2 = ex * ex + ey * ey;
    if (l2 <= 0.0) continue;
    const double t =
        std::clamp(((pr.start.x() - e.a.x()) * ex + (pr.start.y() - e.a.y()) * ey) / l2, 0.0, 1.0);
    const Point q(e.a.x() + t * ex, e.a.y() + t * ey);
    const double l = std::sqrt(l2);
    const Point beyond(q.x() + p.escape_margin_m * ey / l, q.y() - p.escape_margin_m * ex / l);
    exits.push_back({bg::distance(q, pr.start), q, beyond});
  }
  std::sort(exits.begin(), exits.end(),
            [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
  if (!exits.empty() && exits.front().d <= p.boundary_tolerance_m &&
      !space.strictly_inside(exits.front().on)) {
    out.kind = Exit::Kind::kOnBoundary;
    out.from = exits.front().on;
    out.depth_m = exits.front().d;
    return out;
  }
  // A way out never crosses what CB was grown from (a thin wall's far side can be the
  // nearest free water, when its C-obstacle is merged with another's). An obstacle the
  // vehicle's estimate is already in or on does not count: every leg would meet it.
  std::vector<const geometry::Polygon*> around;
  for (const auto& o : pr.obstacles) {
    if (!bg::intersects(pr.start, o)) around.push_back(&o);
  }
  const auto crosses = [&](const Point& to) {
    const geometry::Segment leg(pr.start, to);
    for (const auto* o : around) {
      if (bg::intersects(leg, *o)) return true;
    }
    return false;
  };
  const auto leg_to = [&](const Point& to) {
    out.kind = Exit::Kind::kLeg;
    out.leg.start = pr.start;
    out.leg.end = to;
    out.leg.length_m = bg::distance(out.leg.start, out.leg.end);
    out.leg.travel_time_s = edge_time(pr, out.leg.start, out.leg.end);
    out.from = to;
    return out;
  };
  const Candidate* nearest = nullptr;  // the nearest way out, crossing or not
  for (std::size_t i = 0; i < exits.size() && i < 64; ++i) {
    if (space.strictly_inside(exits[i].at)) continue;
    if (!nearest) nearest = &exits[i];
    if (!crosses(exits[i].at)) return leg_to(exits[i].at);
  }
  // Every way out nearby crosses an obstacle: the nearest, as without the obstacles, rather
  // than none.
  if (nearest) return leg_to(nearest->at);
  out.kind = Exit::Kind::kTrapped;
  return out;
}

}  // namespace taut::planning

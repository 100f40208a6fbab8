#pragma once
// The free space of one map: CB prepared for the planner's queries (inside, on the boundary,
// does a segment enter), and the corners a rubber band can wrap. Part of the planner; public
// so that tests and baselines can ask the same questions the planner does.

#include <cstdint>
#include <vector>

#include <boost/geometry/index/rtree.hpp>

#include "common/geometry/geometry.hpp"

namespace taut::planning {

class FreeSpace {
 public:
  struct Edge {
    geometry::Point a, b;
  };
  // A convex corner of CB (the ring turns left here, interior angle < 180 deg, for outer rings
  // and holes alike): the vertices a taut band can wrap.
  struct Corner {
    geometry::Point p, prev, next;
  };

  explicit FreeSpace(const geometry::MultiPolygon& cb);

  const geometry::MultiPolygon& cb() const { return cb_; }
  const std::vector<Corner>& corners() const { return corners_; }
  const std::vector<Edge>& edges() const { return edges_; }
  // Every vertex of CB, corners or not (for baselines over the full visibility graph).
  std::vector<geometry::Point> vertices() const;

  // Inside CB by more than `tol` (a point rounding puts a hair inside an edge is on it).
  bool strictly_inside(const geometry::Point& p, double tol = 1e-7) const;
  // Within `tol` of CB's boundary.
  bool on_boundary(const geometry::Point& p, double tol) const;
  // Does the segment a-b enter the interior of CB? Touching the boundary, running along it or
  // through a vertex is allowed.
  bool enters(const geometry::Point& a, const geometry::Point& b) const;

 private:
  using Entry = std::pair<geometry::Box, std::size_t>;
  using Tree = boost::geometry::index::rtree<Entry, boost::geometry::index::rstar<16>>;

  geometry::MultiPolygon cb_;
  std::vector<Edge> edges_;
  std::vector<Corner> corners_;
  Tree edge_tree_, poly_tree_;
  mutable std::vector<Entry> hits_;
};

// The line through the corner toward q leaves both ring neighbours on one side: a band from
// q wraps the corner instead of cutting into it (two cross products, no square root).
bool tangent(const FreeSpace::Corner& c, const geometry::Point& q);

// Orientation of b relative to the line o-a: +1 left, -1 right, 0 within `tol` (of the cross
// product).
double cross(const geometry::Point& o, const geometry::Point& a, const geometry::Point& b);
int orient(const geometry::Point& o, const geometry::Point& a, const geometry::Point& b,
           double tol);

}  // namespace taut::planning

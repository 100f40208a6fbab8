#pragma once
// C-obstacles from modelled obstacles (Fig. 2): each obstacle grown by d_c (plus the slack its
// outline may lie inside the evidence), then the union of those whose growths overlap. Corners
// that face a neighbour across a door of nearly 2 d get fine arcs (geometry::door_corners),
// so an obstacle is also regrown when its doors change with its neighbours. Kept
// from one map version to the next: an obstacle is regrown only when its outline or slack
// changed, overlapping pairs are found through an R-tree of the grown boxes (and a pair's
// verdict is kept while neither was regrown), and a group is united again only when one of
// its members changed.

#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::mapping {

struct CObstacle {
  geometry::Polygon shape;
  std::vector<std::uint32_t> obstacle_ids;  // the obstacles it grew from, ascending
};

class CObstacleBuilder {
 public:
  struct Input {
    std::uint32_t id;
    const geometry::Polygon* shape;
    double slack_m;  // grown by d_c + this
  };
  CObstacleBuilder(double clearance_m, int points_per_circle)
      : clearance_m_(clearance_m), points_per_circle_(points_per_circle) {}
  // A new d_c: everything is regrown at the next build.
  void set_clearance(double clearance_m);
  // The C-obstacles of this set of obstacles, ordered by their obstacle ids.
  std::vector<CObstacle> build(const std::vector<Input>& obstacles);

  struct Stats {
    std::size_t regrown = 0, united = 0;  // in the last build
    geometry::GrowStats growth;           // unions tried again or kept apart, in the last build
  };
  const Stats& stats() const { return stats_; }

 private:
  struct Grown {
    geometry::Polygon shape;  // the outline it was grown from
    double slack_m = 0;
    geometry::MultiPolygon grown;
    geometry::Box box;
    std::vector<bool> doors;                // geometry::door_corners at its last growth
    std::vector<std::uint32_t> neighbours;  // the obstacles near it then, ascending ids
    bool fresh = true;                      // regrown in this build
  };
  std::vector<std::pair<std::uint32_t, Grown*>> regrow(const std::vector<Input>& obstacles);
  std::vector<std::vector<std::size_t>> group(
      const std::vector<std::pair<std::uint32_t, Grown*>>& order);
  std::vector<CObstacle> unite(const std::vector<std::pair<std::uint32_t, Grown*>>& order,
                               const std::vector<std::vector<std::size_t>>& groups);

  double clearance_m_;
  int points_per_circle_;
  std::unordered_map<std::uint32_t, Grown> grown_;
  std::unordered_map<std::uint64_t, bool> meets_;                        // id pair -> overlap
  std::map<std::vector<std::uint32_t>, geometry::MultiPolygon> unions_;  // by member ids
  Stats stats_;
};

}  // namespace taut::mapping

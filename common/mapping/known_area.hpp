#pragma once
// The known area (paper, section III: the VRBVG assumes that the unknown area holds no
// obstacle): the union of the sonar footprints seen so far, simplified, kept by tile of 128 m
// so that a frame's cost does not grow with the mission.

#include <cstdint>
#include <map>

#include "common/geometry/geometry.hpp"
#include "common/mapping/frame.hpp"

namespace taut::mapping {

struct KnownAreaParams {
  double simplify_m = 1.0;    // simplification tolerance
  double min_move_m = 1.0;    // add a footprint after this much motion...
  double min_turn_deg = 3.0;  // ...or this much turn
};

class KnownArea {
 public:
  explicit KnownArea(KnownAreaParams p) : p_(p) {}
  // Adds the footprint of `scan` taken at `pose`, unless the vehicle has moved and turned
  // less than the params' thresholds since the last one. True if it was added.
  bool add(const SonarScan& scan, const Pose& pose);
  // The area as pieces cut to the tiles: pieces of neighbouring tiles share their border
  // (lengths and areas add up; the pieces are not one valid multipolygon, so take them one
  // at a time). Ordered by tile.
  geometry::MultiPolygon pieces() const;

  static constexpr double kTile_m = 128.0;

 private:
  KnownAreaParams p_;
  bool have_pose_ = false;
  Pose last_;
  struct Tile {
    geometry::MultiPolygon wide, piece;
  };
  std::map<std::int64_t, Tile> tiles_;
};

}  // namespace taut::mapping

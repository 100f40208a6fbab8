#pragma once
// The obstacle modeller (paper, section II: "dot areas" modelled as polygons, grown by d_c
// into C-obstacles, Figs. 1-2) as a pure library: update(scan, pose, t) -> map. Its parts,
// each in its own file with its own tests:
//
//   detection.hpp      CA-CFAR (default) or a threshold along each beam -> echoes; the
//                      detector's false-alarm rate and the sensor model (log-odds of a hit
//                      and of a pass-through)
//   evidence_grid.hpp  a sparse world grid of log-odds: shadows, hits spread by the stated
//                      position error, pass-through, fading and age-out; a cell is an obstacle
//                      from confirm_log_odds until it falls below release_log_odds
//   outline.hpp        connected confirmed cells (gaps up to `link_cells` bridged) traced into
//                      rectilinear outlines (concave shapes and one-sided walls stay thin)
//   this file          the labelling: clusters of confirmed cells keep their ids from map to
//                      map; each piece simplified to the vertex bound, or its convex hull as in
//                      the paper unless the hull would swallow water the sonar saw free
//   c_obstacles.hpp    each polygon grown by d_c, then the union of overlapping ones (Fig. 2)
//   known_area.hpp     the union of the sonar footprints seen so far, kept by tile
//   pose_history.hpp   the navigation pose at a ping's time
//   tracker.hpp        what the sonar sees move: blobs of each frame's echoes, associated
//                      across frames, a constant-velocity Kalman filter per track; a moving
//                      track's echoes are taken out before the evidence grid (no trail).
//
// Known-a-priori obstacles are given at construction and kept forever.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/mapping/c_obstacles.hpp"
#include "common/mapping/detection.hpp"
#include "common/mapping/evidence_grid.hpp"
#include "common/mapping/frame.hpp"
#include "common/mapping/known_area.hpp"
#include "common/mapping/modeller_params.hpp"
#include "common/mapping/pose_history.hpp"
#include "common/mapping/tracker.hpp"

namespace taut::mapping {

struct ModelledObstacle {
  std::uint32_t id = 0;
  geometry::Polygon shape;
  std::uint32_t hits = 0;  // frames in which it was detected
  bool confirmed = false;
  bool known_a_priori = false;
  double first_seen_s = 0, last_seen_s = 0;
  bool convex = false;             // modelled as its convex hull
  double outline_tolerance_m = 0;  // the outline may lie this far inside the evidence (its
                                   // simplification); C-obstacles grow by d_c plus this
  // A moving track (Map::moving): its velocity, its covariance (nn, ne, ee) and the position's
  // 1-sigma, at stamp_s, the time of `shape`.
  bool moving = false;
  std::array<double, 2> velocity_mps{};
  std::array<double, 3> velocity_cov{};
  double position_sigma_m = 0, stamp_s = 0;
};

struct Map {
  std::uint64_t version = 0;
  double clearance_m = 0;
  std::vector<ModelledObstacle> obstacles;
  std::vector<CObstacle> c_obstacles;  // of `obstacles` only
  // What the sonar sees move (the tracker's moving tracks): their echoes are not evidence, and
  // they are not grown into c_obstacles; the planner plans against where they will be.
  std::vector<ModelledObstacle> moving;
  // The union of the sonar footprints seen so far, as pieces cut to 128 m tiles: pieces of
  // neighbouring tiles share their border (lengths and areas add up; the pieces are not one
  // valid multipolygon, so take them one at a time).
  geometry::MultiPolygon known_area;
};

struct UpdateStats {
  std::size_t detections = 0;
  std::size_t masked = 0;   // echoes inside a moving obstacle's mask, not taken as evidence
  std::size_t tracked = 0;  // echoes of moving tracks, not taken as evidence
  std::size_t cells = 0;
  bool changed = false;
};

class Modeller {
 public:
  Modeller(ModellerParams p, std::vector<geometry::Polygon> known_obstacles = {});

  // One sonar frame taken at `pose` (the navigation pose at the ping) at time t. `moving`: where
  // obstacles known to move (contacts) are at t, grown by their uncertainty; echoes inside
  // are theirs and add no evidence, so a contact leaves no trail of static cells.
  UpdateStats update(const SonarScan& scan, const Pose& pose, double t_s,
                     const std::vector<geometry::Polygon>& moving = {});
  // Removes the detections inside any of `masks`; returns how many.
  static std::size_t drop_masked(Detections& d, const std::vector<geometry::Polygon>& masks);
  const Map& map() const { return map_; }
  const Tracker& tracker() const { return tracker_; }
  // A new d_c (e.g. from the MissionGoal): regrows every C-obstacle.
  void set_clearance(double clearance_m);
  const ModellerParams& params() const { return p_; }

  // Shapes that left the modeller as their convex hull because Boost.Geometry called them
  // invalid (a self-intersecting union or outline): every obstacle and C-obstacle in map()
  // passes boost::geometry::is_valid, and a hull holds all of the shape it replaced.
  std::uint64_t repaired_shapes() const { return repaired_; }

  // The echoes of the last frame, world frame (for tests and plots).
  const std::vector<geometry::Point>& last_detections() const { return detections_.points; }

 private:
  bool near_known(const geometry::Point& p) const;
  void count_sightings(const std::vector<std::int64_t>& hit, double t);
  void rebuild_obstacles(const FrameView& view, double t);
  std::vector<std::vector<std::int64_t>> changed_clusters(
      std::unordered_set<std::uint32_t>& touched);
  void label(const std::vector<std::int64_t>& cluster,
             const std::unordered_map<std::uint32_t, ModelledObstacle>& previous,
             std::unordered_set<std::uint32_t>& taken, const FrameView& view, double t,
             std::vector<ModelledObstacle>& result);
  // Connected confirmed cells (within link_cells of each other) reachable from the seeds.
  std::vector<std::vector<std::int64_t>> clusters_from(
      const std::vector<std::int64_t>& seeds) const;
  // One piece as an obstacle: simplified to the vertex bound, its hull unless concave.
  ModelledObstacle model_piece(geometry::Polygon piece, std::uint32_t id, const FrameView& view,
                               double t, const ModelledObstacle* previous);
  // The cluster an obstacle was traced from (its own id for a cluster's first piece).
  std::uint32_t owner(std::uint32_t obstacle_id) const;
  void rebuild_c_obstacles();
  void add_footprint(const SonarScan& scan, const Pose& pose);

  ModellerParams p_;
  EvidenceGrid grid_;
  Map map_;
  std::vector<ModelledObstacle> known_;
  std::vector<geometry::Box> known_boxes_;  // grown by one cell
  Detections detections_;                   // the last frame's
  std::uint32_t next_id_ = 1;
  std::uint64_t repaired_ = 0;
  std::unordered_map<std::uint32_t, bool> concave_;  // sticky: hull would swallow free water
  std::unordered_map<std::uint32_t, std::size_t> cluster_cells_;  // cells per id, last build
  std::unordered_map<std::uint32_t, std::uint32_t> owner_;        // piece id -> cluster id
  CObstacleBuilder c_obstacles_;
  KnownArea known_area_;
  Tracker tracker_;
  // Returns whether it took evidence away (a track called moving takes its past echoes').
  bool track(const SonarScan& scan, const Pose& pose, double t, UpdateStats& st);
};

}  // namespace taut::mapping

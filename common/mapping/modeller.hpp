#pragma once
// The obstacle modeller (paper, section II: "dot areas" modelled as polygons, grown by d_c
// into C-obstacles, Figs. 1-2) as a pure library: update(scan, pose, t) -> map.
//
//   detection   CA-CFAR (default) or a threshold along each beam -> echoes (range, beam)
//   evidence    a sparse world grid of log-odds: a detection adds log(P_d / P_fa), from the
//               detector's false-alarm rate (CFAR's from its window, the threshold's from the
//               frame's noise level) over the bins and beams of the cell; a cell the beams
//               saw through adds log((1 - P_d) / (1 - P_fa)). A beam is seen through up to
//               its first echo in a cell already believed occupied: noise does not shadow.
//               With a stated position error a hit is spread over the cells it could be in
//               (within 2 sigma, its false-alarm rate that of all of them), and a cell
//               counts as seen through only if every beam within 1 sigma saw past it.
//               Evidence fades with a half-life; a cell is an obstacle from confirm_log_odds
//               until it falls below release_log_odds
//   polygons    connected confirmed cells (gaps up to `link_cells` bridged by a closing,
//               diagonal steps filled), traced into rectilinear outlines (concave shapes and
//               one-sided walls stay thin; every piece kept) and simplified; a compact cluster
//               becomes its convex hull, as in the paper, unless the hull would swallow water the
//               sonar has seen to be free
//   C-obstacles each polygon grown by d_c (round joins outside the true offset), then the
//               union of overlapping ones (Fig. 2); vertex counts bounded
//   known area  the union of the sonar footprints seen so far, simplified, kept by tile so
//               that a frame's cost does not grow with the mission
//
// Known-a-priori obstacles are given at construction and kept forever.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/mapping/c_obstacles.hpp"

namespace taut::mapping {

struct ModellerParams {
  std::string detector = "cfar";  // "cfar" | "threshold"
  double threshold = 50.0;        // amplitude for "threshold"
  double cfar_scale = 5.0;        // detection when amplitude > scale x training mean
  int cfar_training_bins = 8;     // each side
  int cfar_guard_bins = 2;        // each side
  double cell_m = 0.5;            // evidence grid resolution
  // The sensor model: a frame's detection in a cell adds log(P_d / P_fa) to its log-odds
  // (at most 1), a beam that saw through it adds log((1 - P_d) / (1 - P_fa)); P_fa is the
  // detector's false-alarm rate over the cell's range bins and beams.
  double detection_probability = 0.5;   // P_d: an obstacle in a cell is detected in a frame
  double false_alarm_floor = 1e-4;      // least P_fa per range bin (false returns, clutter)
  double confirm_log_odds = 2.5;        // an obstacle from this log-odds up (3 clean hits)...
  double release_log_odds = 0.5;        // ...until it falls below this
  double evidence_half_life_s = 600.0;  // log-odds decay toward "unknown"
  double age_out_s = 4.0;               // unconfirmed cells not hit for this long go
  double position_sigma_m = 0.0;        // the navigation's stated 1-sigma position error
  double bridge_m = 3.0;                // nearest echoes of neighbouring beams: one surface
  int link_cells = 2;                   // cells this close (Chebyshev) belong to one obstacle
  double simplify_m = 0.4;              // outline simplification tolerance
  int max_vertices = 48;                // per obstacle outline
  double clearance_m = geometry::kDefaultClearanceM;  // d_c
  int points_per_circle = 16;                         // round joins of the growth
  double known_area_simplify_m = 1.0;
  double known_area_min_move_m = 1.0;    // add a footprint after this much motion...
  double known_area_min_turn_deg = 3.0;  // ...or this much turn

  template <class V>
  void describe(V& v) {
    v.choice("detector", detector, {"threshold", "cfar"},
             "threshold: amplitude above `threshold`; cfar: cell-averaging CFAR along each beam");
    v.number("threshold", threshold, 1.0, 255.0, "detection amplitude [0..255]");
    v.number("cfar_scale", cfar_scale, 1.0, 100.0, "CFAR: amplitude over training mean");
    v.integer("cfar_training_bins", cfar_training_bins, 1, 64, "CFAR training bins each side");
    v.integer("cfar_guard_bins", cfar_guard_bins, 0, 16, "CFAR guard bins each side");
    v.number("cell_m", cell_m, 0.1, 5.0, "evidence grid cell size [m]");
    v.number("detection_probability", detection_probability, 0.01, 0.99,
             "P_d: probability that an obstacle in a cell is detected in a frame");
    v.number("false_alarm_floor", false_alarm_floor, 1e-9, 0.5,
             "least false-alarm probability per range bin the sensor model assumes (false "
             "returns, clutter)");
    v.number("confirm_log_odds", confirm_log_odds, 0.1, 50.0,
             "a cell is an obstacle from this log-odds up (a clean hit adds at most 1)");
    v.number("release_log_odds", release_log_odds, 0.0, 50.0,
             "an obstacle cell is cleared when its log-odds falls below this");
    v.number("evidence_half_life_s", evidence_half_life_s, 1.0, 1e6,
             "half-life of a cell's evidence: cells not seen again fade [s]");
    v.number("age_out_s", age_out_s, 0.1, 600.0, "unconfirmed cells not hit for this long go [s]");
    v.number("position_sigma_m", position_sigma_m, 0.0, 10.0,
             "the navigation's stated 1-sigma position error per axis: a hit is spread over "
             "the cells it could be in, and a cell is seen through only clear of it [m]");
    v.number("bridge_m", bridge_m, 0.0, 20.0,
             "the nearest echoes of neighbouring beams this close are one surface: the cells "
             "between them are hit too (0: off) [m]");
    v.integer("link_cells", link_cells, 1, 10, "cells this close belong to one obstacle");
    v.number("simplify_m", simplify_m, 0.0, 5.0, "outline simplification tolerance [m]");
    v.integer("max_vertices", max_vertices, 4, 1000, "vertex bound per obstacle outline");
    v.number("clearance_m", clearance_m, 0.0, 500.0,
             "d_c, growth into C-obstacles, until a MissionGoal brings the mission's [m]");
    v.integer("points_per_circle", points_per_circle, 8, 128, "vertices per circle of the growth");
    v.number("known_area_simplify_m", known_area_simplify_m, 0.0, 20.0,
             "known-area simplification tolerance [m]");
    v.number("known_area_min_move_m", known_area_min_move_m, 0.0, 50.0,
             "add a footprint to the known area after this much motion [m]");
    v.number("known_area_min_turn_deg", known_area_min_turn_deg, 0.0, 90.0,
             "... or this much turn [deg]");
  }
};

// A polar sonar image (what SonarImage carries).
struct SonarScan {
  int beams = 0, bins = 0;
  double range_min_m = 0, range_resolution_m = 0, range_max_m = 0;
  double fov_rad = 0;
  const float* beam_angles_rad = nullptr;   // beams
  const std::uint8_t* intensity = nullptr;  // beams x bins, beam-major
};

struct Pose {
  double x_m = 0, y_m = 0, psi_rad = 0;
};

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
};

struct Map {
  std::uint64_t version = 0;
  double clearance_m = 0;
  std::vector<ModelledObstacle> obstacles;
  std::vector<CObstacle> c_obstacles;
  // The union of the sonar footprints seen so far, as pieces cut to 128 m tiles: pieces of
  // neighbouring tiles share their border (lengths and areas add up; the pieces are not one
  // valid multipolygon, so take them one at a time).
  geometry::MultiPolygon known_area;
};

struct UpdateStats {
  std::size_t detections = 0;
  std::size_t cells = 0;
  bool changed = false;
};

class Modeller {
 public:
  Modeller(ModellerParams p, std::vector<geometry::Polygon> known_obstacles = {});
  ~Modeller();
  Modeller(Modeller&&) noexcept;
  Modeller& operator=(Modeller&&) noexcept;

  // One sonar frame taken at `pose` (the navigation pose at the ping) at time t.
  UpdateStats update(const SonarScan& scan, const Pose& pose, double t_s);
  const Map& map() const { return map_; }
  // A new d_c (e.g. from the MissionGoal): regrows every C-obstacle.
  void set_clearance(double clearance_m);
  const ModellerParams& params() const { return p_; }

  // The echoes of the last frame, world frame (for tests and plots).
  const std::vector<geometry::Point>& last_detections() const { return detections_; }

 private:
  struct Grid;
  void detect(const SonarScan& scan, const Pose& pose);
  bool near_known(const geometry::Point& p) const;
  // This frame's beams through q (the beam, both neighbours, and every beam within the
  // stated position error) saw past it: no credible echo before q plus a cell and that
  // error; q between the near edge and `far_limit_m`.
  bool seen_through(const SonarScan& scan, const Pose& pose, const geometry::Point& q,
                    double far_limit_m) const;
  void rebuild_obstacles(const SonarScan& scan, const Pose& pose, double t);
  // Connected confirmed cells (within link_cells of each other) reachable from the seeds.
  std::vector<std::vector<std::int64_t>> clusters_from(
      const std::vector<std::int64_t>& seeds) const;
  // A cluster's outline pieces, closed and traced, largest first, holes in their piece.
  std::vector<geometry::Polygon> outlines(const std::vector<std::int64_t>& cluster) const;
  // One piece as an obstacle: simplified to the vertex bound, its hull unless concave.
  ModelledObstacle model_piece(geometry::Polygon piece, std::uint32_t id, const SonarScan& scan,
                               const Pose& pose, double t, const ModelledObstacle* previous);
  // The cluster an obstacle was traced from (its own id for a cluster's first piece).
  std::uint32_t owner(std::uint32_t obstacle_id) const;
  void rebuild_c_obstacles();
  void add_footprint(const SonarScan& scan, const Pose& pose);

  ModellerParams p_;
  std::unique_ptr<Grid> grid_;
  Map map_;
  std::vector<ModelledObstacle> known_;
  std::vector<geometry::Box> known_boxes_;  // grown by one cell
  std::vector<geometry::Point> detections_;
  // Log-odds of a hit and of a pass-through at range r, this frame's detector.
  // The sensor model at range r_m: a cell's false-alarm probability in a frame (over `cells`
  // cells for a spread hit), and the log-odds a hit and a pass-through add.
  double false_alarm(const SonarScan& scan, double r_m, double cells) const;
  double hit_evidence(const SonarScan& scan, double r_m, double cells) const;
  double miss_evidence(const SonarScan& scan, double r_m) const;
  // Half the evidence of a confirmation: an echo there shadows its beam, and a cell there
  // links the obstacles it touches.
  double half_confirmed() const { return p_.confirm_log_odds / 2.0; }

  std::vector<int> detection_beams_;  // per detection, its beam
  std::vector<double> detection_ranges_;
  std::vector<double> shadow_;  // per beam, first credible echo range (+inf none)
  double false_alarm_bin_ = 0;  // this frame's detector, per range bin
  std::uint32_t next_id_ = 1;
  bool have_footprint_pose_ = false;
  Pose footprint_pose_;
  std::unordered_map<std::uint32_t, bool> concave_;  // sticky: hull would swallow free water
  std::unordered_map<std::uint32_t, std::size_t> cluster_cells_;  // cells per id, last build
  std::unordered_map<std::uint32_t, std::uint32_t> owner_;        // piece id -> cluster id
  CObstacleBuilder c_obstacles_;
  // The known area by tile (see Map::known_area), ordered for a stable output.
  static constexpr double kKnownTile_m = 128.0;
  struct KnownTile {
    geometry::MultiPolygon wide, piece;
  };
  std::map<std::int64_t, KnownTile> known_tiles_;
};

// Pose at time t from a short history of navigation fixes (linear in position, shortest
// way in heading); clamps to the ends. Times must increase.
class PoseHistory {
 public:
  explicit PoseHistory(double keep_s = 5.0) : keep_s_(keep_s) {}
  void add(double t_s, const Pose& p);
  bool empty() const { return items_.empty(); }
  // False when t is more than `max_extrapolation_s` outside the history.
  bool at(double t_s, Pose& out, double max_extrapolation_s = 0.25) const;

 private:
  double keep_s_;
  std::vector<std::pair<double, Pose>> items_;
};

}  // namespace taut::mapping

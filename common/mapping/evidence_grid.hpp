#pragma once
// The modeller's evidence grid (modeller.hpp): a sparse world grid of log-odds that one sonar
// frame at a time updates.
//
//   shadows       a beam is blind beyond its first echo in a cell already believed occupied
//                 (half a confirmation's evidence) or at an obstacle known a priori: noise
//                 does not shadow
//   hits          the strongest per cell per frame; with a stated position error a hit is
//                 spread over the cells it could be in (within 2 sigma, Gaussian weights);
//                 the nearest echoes of neighbouring beams closer than bridge_m are one
//                 surface, the cells between them hit too
//   pass-through  cells under the footprint, not hit, that every beam within 1 sigma saw past
//   fading        evidence fades with a half-life; unconfirmed cells not hit for age_out_s go,
//                 confirmed ones when they fall below release_log_odds (a slice of them is
//                 visited each frame, so cells out of sight fade too)
// Cells are filed by tile of 16 cells a side, so a frame visits only the tiles under its
// footprint, never the whole map. The labelling (modeller.cpp) keeps its cluster ids here.

#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/mapping/detection.hpp"
#include "common/mapping/frame.hpp"
#include "common/mapping/modeller_params.hpp"

namespace taut::mapping {

// What one frame saw: per beam, the range of its first credible echo (+inf: none).
class FrameView {
 public:
  FrameView(const ModellerParams& p, const SonarScan& scan, const Pose& pose)
      : shadow(static_cast<std::size_t>(scan.beams), std::numeric_limits<double>::infinity()),
        cell_m_(p.cell_m),
        sigma_m_(p.position_sigma_m),
        scan_(scan),
        pose_(pose) {}
  // This frame's beams through q (the beam, both neighbours, and every beam within the
  // stated position error) saw past it: no credible echo before q plus a cell and that
  // error; q between the near edge and `far_limit_m`.
  bool seen_through(const geometry::Point& q, double far_limit_m) const;
  const SonarScan& scan() const { return scan_; }
  const Pose& pose() const { return pose_; }

  std::vector<double> shadow;

 private:
  double cell_m_, sigma_m_;
  SonarScan scan_;  // the frame's view of the image: the image outlives it
  Pose pose_;
};

class EvidenceGrid {
 public:
  struct Cell {
    double log_odds = 0;
    bool confirmed = false;
    std::uint64_t hit_frame = 0;
    double last_hit_s = 0;
    double updated_s = 0;           // log_odds decayed to this time
    std::uint32_t faded_round = 0;  // the confirmed list's round that last visited it
    std::uint32_t id = 0;           // the cluster it was labelled into (confirmed cells)
    std::uint64_t confirmed_frame = 0;
  };
  // Is a point on (within a cell of) an obstacle known a priori: its echoes belong to it.
  using KnownTest = std::function<bool(const geometry::Point&)>;

  explicit EvidenceGrid(const ModellerParams& p) : p_(p) {}

  // One frame: shadows in `view`, then hits, pass-through, fading and age-out. Returns the
  // cells the echoes fell in (sorted); `changed` is set when a cell was confirmed or a
  // confirmed or labelled one went.
  std::vector<std::int64_t> update(const Detections& d, FrameView& view, double t_s,
                                   const KnownTest& near_known, bool& changed);

  // Half the evidence of a confirmation: an echo there shadows its beam, and a cell there
  // links the obstacles it touches.
  double half_confirmed() const { return p_.confirm_log_odds / 2.0; }
  // The log-odds a cell saturates at, either way.
  double saturation() const { return 2.0 * p_.confirm_log_odds; }

  Cell& at(std::int64_t k);
  Cell* find(std::int64_t k);
  const Cell* find(std::int64_t k) const;
  void erase(std::int64_t k);
  // Takes a cell's evidence away (a moving track's past echoes: they were never a standing
  // obstacle); true when that changes an obstacle (the cell was confirmed or labelled).
  bool forget(std::int64_t k);

  std::unordered_map<std::int64_t, Cell> cells;
  std::uint64_t frame = 0;
  // Since the last labelling: cells confirmed, and clusters that lost a confirmed cell.
  std::vector<std::int64_t> dirty;
  std::unordered_set<std::uint32_t> dirty_ids;
  // Per cluster id, its cells at the last labelling.
  std::unordered_map<std::uint32_t, std::vector<std::int64_t>> members;

 private:
  static constexpr int kTileBits = 4;
  static std::int64_t tile_of(std::int64_t k);
  void fade(Cell& cell, double t) const;
  void cast_shadows(const Detections& d, FrameView& view, const KnownTest& near_known);
  std::vector<std::int64_t> add_hits(const Detections& d, int beams, const SensorModel& model,
                                     double t, const KnownTest& near_known, bool& changed);
  // Pass-through, fading and age-out: the cells to remove.
  std::vector<std::int64_t> clear_seen(const FrameView& view, const SensorModel& model, double t);
  void fade_slice(double t, std::vector<std::int64_t>& gone);
  bool going(const Cell& cell) const;

  ModellerParams p_;
  std::unordered_map<std::int64_t, std::vector<std::int64_t>> tiles_;
  std::unordered_set<std::int64_t> unconfirmed_;  // only these age out
  // Confirmed cells, visited a slice per frame so that cells out of sight fade too.
  std::vector<std::int64_t> confirmed_list_;
  std::size_t fade_cursor_ = 0;
  std::uint32_t fade_round_ = 1;
};

}  // namespace taut::mapping

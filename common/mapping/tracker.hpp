#pragma once
// Tracks of what the sonar sees move (issue 36): each frame's echoes grouped into blobs, blobs
// associated with tracks across frames, and a constant-velocity Kalman filter per track for
// its position and velocity with their uncertainty. A part of the modeller (modeller.hpp),
// pure and without the grid: the modeller takes the echoes of moving tracks out of its
// evidence, and hands the tracks on with their velocity.
//
// A track's life (docs/moving-obstacles.md, "Tracks"):
//   born      from a blob no track claimed (at least min_echoes echoes, at most max_extent_m
//             across: a wall is never a track);
//   confirmed after confirm_hits frames with a blob;
//   moving    once confirmed, while its speed is above moving_speed_mps by 3 sigma (and then
//             until it falls below half of it): only moving tracks leave the tracker;
//   coasted   through frames without a blob, on its velocity: a frame whose fan holds its
//             predicted position counts as a miss, one that does not (out of the fan, beyond
//             range) does not, for at most coast_s;
//   dropped   after drop_misses misses in a row, or coast_s without a blob.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::mapping {

struct TrackerParams {
  double link_m = 3.0;               // echoes this close are one blob
  int min_echoes = 3;                // a smaller blob is not tracked
  double max_extent_m = 40.0;        // a blob longer than this is a wall, never a track
  double gate_m = 6.0;               // a blob within this of a track's prediction (plus 3 sigma)
  double measurement_sigma_m = 1.0;  // 1-sigma of a blob's centroid as a position fix
  double accel_sigma_mps2 = 0.05;    // the constant-velocity model's process noise
  int confirm_hits = 6;              // frames with a blob before a track is trusted
  double moving_speed_mps = 0.3;     // slower (or within 3 sigma of 0) is standing still
  int drop_misses = 8;               // misses in view in a row before a track goes
  double coast_s = 15.0;             // longest without a blob
};

struct Blob {
  std::vector<geometry::Point> points;
  geometry::Point centroid;
  double extent_m = 0;  // the largest distance between two of its points' bounding corners
};

struct Track {
  std::uint32_t id = 0;
  std::array<double, 4> x{};   // north, east [m]; v_north, v_east [m/s]
  std::array<double, 16> P{};  // covariance, row-major
  int hits = 0, misses = 0;
  double born_s = 0, last_hit_s = 0, t_s = 0;  // t_s: the state's time
  bool confirmed = false, moving = false;
  double first_moving_s = -1;           // when it was first called moving
  std::vector<geometry::Point> points;  // the last blob's echoes (world NED)
  geometry::Polygon shape;              // their outline (hull), at last_hit_s

  double speed_mps() const;
  // 1-sigma of the position and of each velocity component (the larger axis).
  double position_sigma_m() const;
  double velocity_sigma_mps() const;
};

// The frame's echoes grouped by distance (single linkage at link_m); `blob_of_echo`, if given,
// gets each echo's blob index.
std::vector<Blob> blobs_of(const std::vector<geometry::Point>& echoes, double link_m,
                           std::vector<std::size_t>* blob_of_echo = nullptr);

class Tracker {
 public:
  explicit Tracker(TrackerParams p = {}) : p_(p) {}
  // Whether the frame's fan holds a point (its position could have been seen).
  using InView = std::function<bool(const geometry::Point&)>;
  // One frame at t_s: its echoes (world NED). Returns, per echo, the id of the track whose
  // blob it is in when that track is moving (0 otherwise).
  std::vector<std::uint32_t> update(const std::vector<geometry::Point>& echoes, double t_s,
                                    const InView& in_view);
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackerParams& params() const { return p_; }

 private:
  void predict(Track& t, double to_s) const;
  void correct(Track& t, const geometry::Point& z) const;
  bool is_moving(const Track& t) const;
  TrackerParams p_;
  std::vector<Track> tracks_;
  std::uint32_t next_id_ = 1;
};

}  // namespace taut::mapping

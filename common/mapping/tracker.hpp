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
//   moving    once confirmed, when its speed is above moving_speed_mps by 3 sigma and where
//             it was is seen empty: of its echoes of a while ago (long enough to have moved
//             6 m, 1 to 10 s) where the evidence then held an obstacle, at least 3 and a
//             tenth of those in view are empty now
//             (the beams reach past them), in 6 of the last 10 frames; then until its speed
//             falls below half of moving_speed_mps. A face seen from a moving vehicle shifts
//             as the view changes, but what is behind it is never seen: it does not move.
//             Only moving tracks leave the tracker;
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
  double vacated_m = 6.0;            // the test of where it was: echoes this far back...
  double vacated_share = 0.1;        // ...of which this share seen through now

  template <class V>
  void describe(V& v) {
    v.number("link_m", link_m, 0.1, 20.0, "echoes this close are one blob [m]");
    v.integer("min_echoes", min_echoes, 1, 1000, "a smaller blob is not tracked");
    v.number("max_extent_m", max_extent_m, 1.0, 1000.0,
             "a blob longer than this is a wall, never a track [m]");
    v.number("gate_m", gate_m, 0.5, 100.0,
             "a blob within this of a track's prediction (plus 3 sigma) is the track's [m]");
    v.number("measurement_sigma_m", measurement_sigma_m, 0.01, 20.0,
             "1-sigma of a blob's centroid as a position fix [m]");
    v.number("accel_sigma_mps2", accel_sigma_mps2, 0.0, 10.0,
             "the constant-velocity model's process noise (acceleration) [m/s^2]");
    v.integer("confirm_hits", confirm_hits, 1, 1000,
              "frames with a blob before a track is trusted");
    v.number("moving_speed_mps", moving_speed_mps, 0.01, 30.0,
             "a confirmed track moves above this speed, by 3 sigma [m/s]");
    v.integer("drop_misses", drop_misses, 1, 1000,
              "frames in a row whose fan holds a track without its blob, before it goes");
    v.number("coast_s", coast_s, 0.1, 600.0, "longest a track lives without a blob [s]");
    v.number("vacated_m", vacated_m, 0.5, 100.0,
             "a track moves only where its echoes of when it was this far back (1 to 10 s "
             "ago) are seen through now [m]");
    v.number("vacated_share", vacated_share, 0.01, 1.0,
             "... at least this share of those in view (and 3), in 6 of the last 10 frames");
  }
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
  geometry::Polygon shape;              // the box round them, 0.5 m out, at last_hit_s
  // Its echoes every half second over the last 10 s (time, echoes where the evidence held an
  // obstacle then), oldest first, and the outcome of the last 10 tests of where it was (bit
  // 0: the last).
  std::vector<std::pair<double, std::vector<geometry::Point>>> history;
  std::uint32_t vacated_bits = 0;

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
  // What the frame saw of a point: whether its fan holds it (it could have been seen), whether
  // the evidence so far holds an obstacle there, and whether it is empty now.
  struct View {
    std::function<bool(const geometry::Point&)> in_view;
    std::function<bool(const geometry::Point&)> held;
    std::function<bool(const geometry::Point&)> seen_through;
  };
  // One frame at t_s: its echoes (world NED). Returns, per echo, the id of the track whose
  // blob it is in when that track is moving (0 otherwise).
  std::vector<std::uint32_t> update(const std::vector<geometry::Point>& echoes, double t_s,
                                    const View& view);
  const std::vector<Track>& tracks() const { return tracks_; }
  const TrackerParams& params() const { return p_; }

 private:
  void predict(Track& t, double to_s) const;
  void correct(Track& t, const geometry::Point& z) const;
  bool is_moving(const Track& t) const;
  bool vacated(const Track& t, const View& view) const;
  TrackerParams p_;
  std::vector<Track> tracks_;
  std::uint32_t next_id_ = 1;
};

}  // namespace taut::mapping

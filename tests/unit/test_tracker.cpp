// The modeller's tracks (common/mapping/tracker.hpp): a vessel's echoes become a moving track
// with its velocity, a standing obstacle never moves, a wall is never a track, and a track
// coasts out of the fan and goes after misses in it.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "common/mapping/tracker.hpp"

namespace taut::mapping {
namespace {

using geometry::Point;

// The near face of a box [n0, n0 + 8] x [e0, e0 + 20] seen from the south: echoes along its
// southern edge, each jittered by `noise_m`.
std::vector<Point> face(double n0, double e0, std::mt19937& rng, double noise_m = 0.3) {
  std::normal_distribution<double> jitter(0.0, noise_m);
  std::vector<Point> out;
  for (int i = 0; i <= 20; ++i) out.emplace_back(n0 + jitter(rng), e0 + i + jitter(rng));
  return out;
}

const auto kEverywhere = [](const Point&) { return true; };
const auto kNowhere = [](const Point&) { return false; };

TEST(Tracker, AVesselsEchoesBecomeAMovingTrackWithItsVelocity) {
  std::mt19937 rng(3);
  Tracker tracker;
  const double vn = 0.0, ve = 1.2;  // crossing east at 1.2 m/s
  double first_moving = -1;
  for (int k = 0; k <= 15 * 3; ++k) {  // 3 s at 15 Hz
    const double t = k / 15.0;
    const auto echoes = face(80 + vn * t, -40 + ve * t, rng);
    const auto ids = tracker.update(echoes, t, kEverywhere);
    if (first_moving < 0 && ids[0] != 0) first_moving = t;
  }
  ASSERT_GE(first_moving, 0) << "never called moving";
  EXPECT_LT(first_moving, 2.5);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const Track& tr = tracker.tracks()[0];
  EXPECT_TRUE(tr.moving);
  // The velocity within 0.2 m/s and 10 deg (issue 36's budget, 3 s after the first detection).
  const double speed = tr.speed_mps();
  const double course = std::atan2(tr.x[3], tr.x[2]) * 180.0 / std::numbers::pi;
  std::printf(
      "[ measure ] track of a 1.2 m/s vessel after 3 s: %.3f m/s toward %.2f deg, "
      "sigma %.3f m/s; moving from %.2f s\n",
      speed, course, tr.velocity_sigma_mps(), first_moving);
  EXPECT_NEAR(speed, 1.2, 0.2);
  EXPECT_NEAR(course, 90.0, 10.0);
  EXPECT_LT(tr.velocity_sigma_mps(), 0.2);
}

TEST(Tracker, AStandingObstacleSeenWithNoiseNeverMoves) {
  std::mt19937 rng(5);
  Tracker tracker;
  for (int k = 0; k <= 15 * 60; ++k) {  // a minute
    const auto ids = tracker.update(face(60, 10, rng, 0.5), k / 15.0, kEverywhere);
    for (auto id : ids) ASSERT_EQ(id, 0u) << "called moving at t " << k / 15.0;
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
  EXPECT_FALSE(tracker.tracks()[0].moving);
  EXPECT_LT(tracker.tracks()[0].speed_mps(), 0.1);
}

TEST(Tracker, AWallIsNeverATrackAndTinyBlobsAreNot) {
  Tracker tracker;
  std::vector<Point> wall;
  for (int i = 0; i < 200; ++i) wall.emplace_back(50, -50 + 0.5 * i);  // 100 m long
  wall.emplace_back(20, 20);                                           // a lone false echo
  for (int k = 0; k < 30; ++k) tracker.update(wall, k / 15.0, kEverywhere);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, ATrackCoastsOutOfTheFanAndGoesAfterMissesInIt) {
  std::mt19937 rng(7);
  Tracker tracker;
  double t = 0;
  for (int k = 0; k < 30; ++k, t += 1.0 / 15)
    tracker.update(face(80, 0.5 * t, rng), t, kEverywhere);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const auto id = tracker.tracks()[0].id;
  // Out of the fan for 5 s: coasted, not missed.
  for (int k = 0; k < 75; ++k, t += 1.0 / 15) tracker.update({}, t, kNowhere);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].misses, 0);
  // Back in view where its velocity took it: the same track.
  tracker.update(face(80, 0.5 * t, rng), t, kEverywhere);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  // In view and not there: gone after drop_misses frames.
  for (int k = 0; k < tracker.params().drop_misses - 1; ++k, t += 1.0 / 15) {
    t += 1.0 / 15;
    tracker.update({}, t, kEverywhere);
  }
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.update({}, t + 0.1, kEverywhere);
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, BlobsJoinEchoesWithinTheLinkDistanceOnly) {
  const std::vector<Point> echoes{{0, 0}, {0, 2.9}, {0, 5.8}, {0, 20}, {0, 23.5}};
  std::vector<std::size_t> of;
  const auto blobs = blobs_of(echoes, 3.0, &of);
  ASSERT_EQ(blobs.size(), 3u);
  EXPECT_EQ(of[0], of[1]);
  EXPECT_EQ(of[1], of[2]);
  EXPECT_NE(of[2], of[3]);
  EXPECT_NE(of[3], of[4]);
  EXPECT_EQ(blobs[of[0]].points.size(), 3u);
  EXPECT_NEAR(blobs[of[0]].centroid.y(), 2.9, 1e-12);
  EXPECT_NEAR(blobs[of[0]].extent_m, 5.8, 1e-12);
}

}  // namespace
}  // namespace taut::mapping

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

// What a frame with these echoes saw: everything in view, and empty where no echo is within
// 2 m (the beams past a vacated place reach beyond it).
Tracker::View view_of(const std::vector<Point>& echoes) {
  Tracker::View v;
  v.in_view = [](const Point&) { return true; };
  v.held = [](const Point&) { return true; };
  v.seen_through = [echoes](const Point& q) {
    for (const Point& e : echoes) {
      if (std::hypot(e.x() - q.x(), e.y() - q.y()) < 2.0) return false;
    }
    return true;
  };
  return v;
}
Tracker::View nowhere() {
  Tracker::View v;
  v.in_view = [](const Point&) { return false; };
  v.held = [](const Point&) { return false; };
  v.seen_through = [](const Point&) { return false; };
  return v;
}

// A vessel crossing broadside, its face sliding along itself (the hardest case for telling it
// from a face whose seen part slides, below): its velocity is within issue 36's budget 3 s
// after its first echoes, and it is a moving track once where it was is seen empty.
TEST(Tracker, AVesselsEchoesBecomeAMovingTrackWithItsVelocity) {
  std::mt19937 rng(3);
  Tracker tracker;
  const double ve = 1.2;  // crossing east at 1.2 m/s
  double first_moving = -1, speed_3s = 0, course_3s = 0, sigma_3s = 0;
  for (int k = 0; k <= 15 * 8; ++k) {  // 8 s at 15 Hz
    const double t = k / 15.0;
    const auto echoes = face(80, -40 + ve * t, rng);
    const auto ids = tracker.update(echoes, t, view_of(echoes));
    if (first_moving < 0 && ids[0] != 0) first_moving = t;
    if (k == 15 * 3) {
      ASSERT_EQ(tracker.tracks().size(), 1u);
      const Track& tr = tracker.tracks()[0];
      speed_3s = tr.speed_mps();
      course_3s = std::atan2(tr.x[3], tr.x[2]) * 180.0 / std::numbers::pi;
      sigma_3s = tr.velocity_sigma_mps();
    }
  }
  std::printf(
      "[ measure ] track of a 1.2 m/s vessel 3 s after its first echoes: %.3f m/s toward %.2f "
      "deg, sigma %.3f m/s; a moving track from %.2f s\n",
      speed_3s, course_3s, sigma_3s, first_moving);
  EXPECT_NEAR(speed_3s, 1.2, 0.2);
  EXPECT_NEAR(course_3s, 90.0, 10.0);
  EXPECT_LT(sigma_3s, 0.2);
  ASSERT_GE(first_moving, 0) << "never called moving";
  EXPECT_LT(first_moving, 6.0);
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_TRUE(tracker.tracks()[0].moving);
}

TEST(Tracker, AStandingObstacleSeenWithNoiseNeverMoves) {
  std::mt19937 rng(5);
  Tracker tracker;
  for (int k = 0; k <= 15 * 60; ++k) {  // a minute
    const auto echoes = face(60, 10, rng, 0.5);
    const auto ids = tracker.update(echoes, k / 15.0, view_of(echoes));
    for (auto id : ids) ASSERT_EQ(id, 0u) << "called moving at t " << k / 15.0;
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_TRUE(tracker.tracks()[0].confirmed);
  EXPECT_FALSE(tracker.tracks()[0].moving);
  EXPECT_LT(tracker.tracks()[0].speed_mps(), 0.1);
}

// The part of a long face the fan sees slides along it as the vehicle turns (Fig. 6(a)'s first
// obstacle read 0.56 m/s east this way): the blob's centroid moves, but where it was is never
// seen empty (the face is still there), so it is no moving track.
TEST(Tracker, AFaceWhoseSeenPartSlidesAsTheViewChangesDoesNotMove) {
  std::mt19937 rng(11);
  Tracker tracker;
  Tracker::View v;
  v.in_view = [](const Point&) { return true; };
  v.held = [](const Point&) { return true; };
  v.seen_through = [](const Point& q) { return std::abs(q.x() - 60.0) > 1.5; };  // the face
  for (int k = 0; k <= 15 * 30; ++k) {
    const double t = k / 15.0;
    const auto echoes = face(60, -30 + 0.6 * t, rng);  // 20 m of it, sliding east at 0.6 m/s
    for (auto id : tracker.update(echoes, t, v)) ASSERT_EQ(id, 0u) << "moving at t " << t;
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_GT(tracker.tracks()[0].speed_mps(), 0.3) << "the test must slide the face";
}

TEST(Tracker, AWallIsNeverATrackAndTinyBlobsAreNot) {
  Tracker tracker;
  std::vector<Point> wall;
  for (int i = 0; i < 200; ++i) wall.emplace_back(50, -50 + 0.5 * i);  // 100 m long
  wall.emplace_back(20, 20);                                           // a lone false echo
  for (int k = 0; k < 30; ++k) tracker.update(wall, k / 15.0, view_of(wall));
  EXPECT_TRUE(tracker.tracks().empty());
}

TEST(Tracker, ATrackCoastsOutOfTheFanAndGoesAfterMissesInIt) {
  std::mt19937 rng(7);
  Tracker tracker;
  double t = 0;
  for (int k = 0; k < 30; ++k, t += 1.0 / 15) {
    const auto echoes = face(80, 0.5 * t, rng);
    tracker.update(echoes, t, view_of(echoes));
  }
  ASSERT_EQ(tracker.tracks().size(), 1u);
  const auto id = tracker.tracks()[0].id;
  // Out of the fan for 5 s: coasted, not missed.
  for (int k = 0; k < 75; ++k, t += 1.0 / 15) tracker.update({}, t, nowhere());
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].misses, 0);
  // Back in view where its velocity took it: the same track.
  const auto back = face(80, 0.5 * t, rng);
  tracker.update(back, t, view_of(back));
  ASSERT_EQ(tracker.tracks().size(), 1u);
  EXPECT_EQ(tracker.tracks()[0].id, id);
  // In view and not there: gone after drop_misses frames.
  for (int k = 0; k < tracker.params().drop_misses - 1; ++k, t += 1.0 / 15) {
    t += 1.0 / 15;
    tracker.update({}, t, view_of({}));
  }
  EXPECT_EQ(tracker.tracks().size(), 1u);
  tracker.update({}, t + 0.1, view_of({}));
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

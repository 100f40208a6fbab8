// The promise of issue 32, as a property: over thousands of generated maps made to break growth
// and planning (tests/support/hostile_maps.hpp: touching, overlapping, concave and comb-shaped
// obstacles, frames of walls, d_c 1-50 m, anywhere within +-1e5 m), no path the planner
// returns comes nearer a true obstacle than d_c, measured by an oracle that shares no code
// with the planner or the growth (tests/support/clearance_oracle.hpp). Ten shards of 1,000
// maps, so that ctest runs them side by side.
#include <gtest/gtest.h>

#include <cstdio>

#include "common/geometry/geometry.hpp"
#include "common/planning/clearance_guard.hpp"
#include "common/planning/planner.hpp"
#include "tests/support/clearance_oracle.hpp"
#include "tests/support/hostile_maps.hpp"

namespace taut {
namespace {

constexpr int kShards = 10;
constexpr int kMapsPerShard = 1000;

geometry::Polygon to_polygon(const oracle::Shape& s) {
  std::vector<std::array<double, 2>> outer(s.front().begin(), s.front().end());
  return geometry::make_polygon(outer);
}

class ClearanceProperty : public ::testing::TestWithParam<int> {};

TEST_P(ClearanceProperty, NoPathComesNearerAnObstacleThanDc) {
  test::HostileMapMaker maker(1000u + static_cast<unsigned>(GetParam()));
  int flown = 0, inside = 0, refused = 0, unusable = 0, no_path = 0, unmerged = 0;
  for (int i = 0; i < kMapsPerShard; ++i) {
    const test::HostileMap m = maker.make();
    if (!m.usable) {
      ++unusable;
      continue;
    }
    planning::Problem pr;
    for (const auto& o : m.obstacles) pr.obstacles.push_back(to_polygon(o));
    geometry::GrowStats st;
    geometry::GrowOptions go;
    go.stats = &st;
    pr.cb = geometry::grow(pr.obstacles, m.d_c, go);
    unmerged += static_cast<int>(st.unmerged);
    pr.clearance_m = m.d_c;
    pr.start = {m.start[0], m.start[1]};
    pr.goal = {m.goal[0], m.goal[1]};
    pr.c_u_mps = m.c_u;
    pr.c_v_mps = m.c_v;
    pr.psi_c_rad = m.psi_c;
    planning::Planner planner;
    const planning::Plan p = planner.plan(pr);
    if (!p.refused.empty()) ++refused;
    if (p.segments.empty()) {
      ++no_path;
      continue;
    }
    ++flown;
    std::vector<oracle::Pt> path{{p.segments.front().start.x(), p.segments.front().start.y()}};
    for (const auto& s : p.segments) path.push_back({s.end.x(), s.end.y()});
    const oracle::Closest c = oracle::path_clearance(path, m.obstacles);
    const double need = m.d_c - planning::clearance_tolerance(m.d_c);
    if (c.distance_m < need) {
      ++inside;
      ADD_FAILURE() << "map " << i << " (family " << m.family << ", d_c " << m.d_c << "): segment "
                    << c.segment << " comes within " << c.distance_m << " m of obstacle "
                    << c.shape;
    }
  }
  std::printf(
      "shard %d: %d maps flown, %d without a path, %d unusable; %d inside d_c, "
      "%d refused by the guard, %d unions kept apart\n",
      GetParam(), flown, no_path, unusable, inside, refused, unmerged);
  EXPECT_EQ(inside, 0);
  // The guard is the last line; the growth itself must not need it.
  EXPECT_EQ(refused, 0);
  EXPECT_GT(flown, kMapsPerShard / 2);
}

INSTANTIATE_TEST_SUITE_P(Shards, ClearanceProperty, ::testing::Range(0, kShards));

}  // namespace
}  // namespace taut

namespace taut {
namespace {
using geometry::Point;

// A block and a wall, and a CB that has lost the block's C-obstacle (as Boost's overlay lost
// pieces before issue 32): the guard must refuse the path straight through.
struct Broken {
  planning::Problem whole, missing;
};
Broken broken_map() {
  const geometry::Polygon block =
      geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}});
  const geometry::Polygon wall = geometry::make_polygon({{0, 60}, {100, 60}, {100, 61}, {0, 61}});
  Broken b;
  b.whole.start = {0, 0};
  b.whole.goal = {100, 0};
  b.whole.obstacles = {block, wall};
  b.whole.clearance_m = 5.0;
  b.whole.cb = geometry::grow(b.whole.obstacles, 5.0);
  b.missing = b.whole;
  b.missing.cb = geometry::grow(wall, 5.0);
  return b;
}

TEST(ClearanceGuard, APathThroughAMissingCObstacleIsRefusedAndNothingIsFlown) {
  const Broken b = broken_map();
  planning::Planner planner;
  const planning::Plan p = planner.plan(b.missing);
  EXPECT_EQ(p.status, planning::Status::kNoPath);
  EXPECT_TRUE(p.segments.empty());
  EXPECT_NE(p.refused.find("segment 0 comes within 0.000 m"), std::string::npos) << p.refused;
  EXPECT_NE(p.reason.find("no valid path to fall back on"), std::string::npos) << p.reason;
  EXPECT_EQ(planner.refusals(), 1u);
}

TEST(ClearanceGuard, TheLastValidPathIsFlownOnFromTheVehicleWhenItStillHolds) {
  Broken b = broken_map();
  planning::Planner planner;
  const planning::Plan good = planner.plan(b.whole);
  ASSERT_EQ(good.status, planning::Status::kOk);
  ASSERT_TRUE(good.refused.empty());
  // The vehicle moved 10 m along the first leg; the next map has lost the block.
  const auto& first = good.segments.front();
  const double len = first.length_m;
  b.missing.start = {first.start.x() + 10 * (first.end.x() - first.start.x()) / len,
                     first.start.y() + 10 * (first.end.y() - first.start.y()) / len};
  const planning::Plan p = planner.plan(b.missing);
  EXPECT_EQ(p.status, planning::Status::kOk);
  EXPECT_FALSE(p.refused.empty());
  ASSERT_FALSE(p.segments.empty());
  EXPECT_LT(boost::geometry::distance(p.segments.front().start, b.missing.start), 1e-9);
  EXPECT_EQ(p.segments.size(), good.segments.size());
  EXPECT_LT(boost::geometry::distance(p.segments.back().end, good.segments.back().end), 1e-9);
  EXPECT_TRUE(planning::check_clearance(p, b.missing.obstacles, 5.0).ok);
  EXPECT_EQ(planner.refusals(), 1u);
}

TEST(ClearanceGuard, AFirstSegmentFromInsideTheClearanceMayOnlyMoveAway) {
  const geometry::MultiPolygon block{
      geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}})};
  auto one_leg = [](Point a, Point b) {
    planning::Plan p;
    planning::Segment s;
    s.start = a;
    s.end = b;
    s.length_m = boost::geometry::distance(a, b);
    p.segments.push_back(s);
    return p;
  };
  // 2 m from the face, leaving it: allowed; running along it at 2 m, or nearer: refused.
  EXPECT_TRUE(planning::check_clearance(one_leg({38, 0}, {30, 0}), block, 5.0).ok);
  EXPECT_TRUE(planning::check_clearance(one_leg({38, 0}, {38, 8}), block, 5.0).ok);
  const auto nearer = planning::check_clearance(one_leg({38, 0}, {39, 0}), block, 5.0);
  EXPECT_FALSE(nearer.ok);
  EXPECT_NEAR(nearer.distance_m, 1.0, 1e-12);
  // Beyond the first segment, d_c is required whatever the start.
  planning::Plan two = one_leg({30, 0}, {30, 20});
  two.segments.push_back(one_leg({30, 20}, {50, 14}).segments.front());
  const auto v = planning::check_clearance(two, block, 5.0);
  EXPECT_FALSE(v.ok);
  EXPECT_EQ(v.segment, 1u);
}

}  // namespace
}  // namespace taut

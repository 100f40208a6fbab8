// The modeller's evidence grid in harsher water (issue 22): sonar noise x2 and x4 in open
// water, a thin wall's end under 1 m of navigation noise, and a wall seen edge-on.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "common/geometry/geometry.hpp"
#include "tests/support/sonar_sim.hpp"

namespace taut {
namespace {
namespace bg = boost::geometry;
using geometry::Point;

scenario::Scenario scene(const std::string& obstacles) {
  return scenario::load_scenario_text(R"(name: test
description: "a test scene"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [300, 0]
obstacles:)" + obstacles + "\n");
}

// Rayleigh noise twice and four times the shipped sigma (8), 60 s of water with one real
// obstacle off the track: what the modeller calls an obstacle away from it stays under
// 0.5 % of what it has seen, and the obstacle itself is modelled.
TEST(EvidenceGrid, SonarNoiseDecaysWhileARealObstacleIsModelled) {
  const auto sc = scene(R"(
  - name: block
    points_m: [[60, 25], [70, 25], [70, 35], [60, 35]]
    known: false)");
  for (const double factor : {2.0, 4.0}) {
    test::Survey s;
    s.sonar.noise_sigma = 8.0 * factor;
    const auto r = test::fly_survey(sc, {{0, 0}, {90, 0}}, s);  // 60 s at 1.5 m/s
    std::printf("[ measure ] noise x%.0f, %d frames: %zu obstacles; %s\n", factor, r.frames,
                r.map.obstacles.size(), mapping::to_string(r.eval).c_str());
    ASSERT_GE(r.frames, 899);
    ASSERT_GT(r.eval.known_area_m2, 10000.0);
    EXPECT_LT(r.eval.false_fraction, 0.005) << "noise x" << factor;
    EXPECT_GE(r.eval.covered_fraction, 0.9) << "noise x" << factor;
    EXPECT_TRUE(r.eval.unmodelled.empty()) << "noise x" << factor;
  }
}

// A 0.4 m wall lying on the track, seen end-on through 1 m of white navigation noise: the
// hits of its end spread over several cells; the end must still be confirmed, well before
// the vehicle is at the clearance.
TEST(EvidenceGrid, AThinWallsEndIsConfirmedUnderOneMetreOfNavigationNoise) {
  const auto sc = scene(R"(
  - name: wall
    points_m: [[60, -0.2], [160, -0.2], [160, 0.2], [60, 0.2]]
    known: false)");
  test::Survey s;
  s.nav_noise_m = 1.0;
  s.modeller.position_sigma_m = 1.0;                          // the navigation's stated 1-sigma
  const auto r = test::fly_survey(sc, {{0, 0}, {30, 0}}, s);  // stops 30 m short of the end
  double nearest = 1e9;
  for (const auto& o : r.map.obstacles)
    nearest = std::min(nearest, bg::distance(Point(60, 0), o.shape));
  std::printf(
      "[ measure ] wall end under 1 m nav noise, %d frames: %zu obstacles, nearest "
      "%.2f m from the end\n",
      r.frames, r.map.obstacles.size(), nearest);
  EXPECT_LT(nearest, 1.5) << "the wall's end was not confirmed";
  // And nothing confirmed in the water in front of it.
  for (const auto& o : r.map.obstacles) {
    EXPECT_FALSE(bg::covered_by(Point(55, 0), o.shape));
  }
}

// A 60 m wall parallel to the track, 12 m to starboard, seen at grazing incidence for 30
// frames (2 s): one outline, not fragments.
TEST(EvidenceGrid, AWallSeenEdgeOnYieldsOneOutline) {
  const auto sc = scene(R"(
  - name: wall
    points_m: [[10, 12], [70, 12], [70, 12.4], [10, 12.4]]
    known: false)");
  test::Survey s;
  const auto r = test::fly_survey(sc, {{0, 0}, {3.0, 0}}, s);  // 30 frames at 1.5 m/s, 15 Hz
  std::printf("[ measure ] edge-on wall, %d frames: %s; %zu obstacles\n", r.frames,
              mapping::to_string(r.eval).c_str(), r.map.obstacles.size());
  ASSERT_EQ(r.frames, 30);
  EXPECT_EQ(r.map.obstacles.size(), 1u);
  EXPECT_GE(r.eval.covered_fraction, 0.8);
}

// A 0.4 m wall 15 m to port of a 120 m leg, under 1 m of white navigation noise. A hit is
// spread over the cells within 2 sigma; near the vehicle, where a cell spans dozens of beams,
// noise spread that way once confirmed small obstacles on the track itself (3 of them here;
// one in a bay of the walls family, seed 2, turned the vehicle into a wall). The track stays
// clear, and the wall is not modelled wider than its error band: its outline reaches at most
// 2 sigma in front of the near face (2.5 m before this test).
TEST(EvidenceGrid, AWallUnderNavigationNoiseLeavesTheTrackClear) {
  const auto sc = scene(R"(
  - name: wall
    points_m: [[0, -15.4], [200, -15.4], [200, -15], [0, -15]]
    known: false)");
  test::Survey s;
  s.nav_noise_m = 1.0;
  s.modeller.position_sigma_m = 1.0;
  const auto r = test::fly_survey(sc, {{0, 0}, {120, 0}}, s);  // 80 s at 1.5 m/s
  double intrusion = 0;  // how far the model reaches from the near face toward the track
  for (const auto& o : r.map.obstacles) {
    geometry::Box b;
    bg::envelope(o.shape, b);
    std::printf("  obstacle x %.1f..%.1f, y %.1f..%.1f\n", b.min_corner().x(), b.max_corner().x(),
                b.min_corner().y(), b.max_corner().y());
    EXPECT_LT(b.max_corner().y(), -10.0) << "an obstacle off the wall, near the track";
    for (const auto& q : o.shape.outer()) {
      if (q.x() > 10 && q.x() < 110) intrusion = std::max(intrusion, q.y() + 15.0);
    }
  }
  std::printf(
      "[ measure ] wall under 1 m nav noise, %d frames: %zu obstacles, outline %.2f m "
      "in front of the near face; %s\n",
      r.frames, r.map.obstacles.size(), intrusion, mapping::to_string(r.eval).c_str());
  EXPECT_FALSE(r.map.obstacles.empty());
  EXPECT_GE(r.eval.covered_fraction, 0.9);
  EXPECT_LE(intrusion, 2.0 + 1e-6) << "the wall grew beyond its 2 sigma error band";
}

}  // namespace
}  // namespace taut

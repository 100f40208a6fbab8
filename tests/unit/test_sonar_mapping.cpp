// The sonar emulator against hand-computed geometry and its noise laws, and the modeller's
// map against the truth on the shipped scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "common/geometry/geometry.hpp"
#include "common/mapping/c_obstacles.hpp"
#include "tests/support/sonar_sim.hpp"

namespace taut {
namespace {
namespace bg = boost::geometry;
using geometry::Point;
constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<geometry::Polygon> one_square() {
  return {geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}})};
}

TEST(SonarRay, RangesAndIncidenceMatchHandComputedValues) {
  const sonar::World world(one_square());
  std::vector<const sonar::World::Edge*> edges;
  world.edges_near(0, 0, 100, edges);
  ASSERT_EQ(edges.size(), 4u);
  auto h = sonar::cast_ray(0, 0, 0.0, 100, edges);
  EXPECT_NEAR(h.range_m, 40.0, 1e-12);
  EXPECT_NEAR(h.cos_incidence, 1.0, 1e-12);
  h = sonar::cast_ray(0, 0, 10 * kDeg, 100, edges);  // the x = 40 face at y = 40 tan 10 deg
  EXPECT_NEAR(h.range_m, 40.0 / std::cos(10 * kDeg), 1e-9);
  EXPECT_NEAR(h.cos_incidence, std::cos(10 * kDeg), 1e-9);
  h = sonar::cast_ray(50, -30, 90 * kDeg, 100, edges);  // from the west side, looking east
  EXPECT_NEAR(h.range_m, 20.0, 1e-12);
  h = sonar::cast_ray(0, 0, 0.0, 30, edges);  // out of range
  EXPECT_TRUE(std::isinf(h.range_m));
  h = sonar::cast_ray(0, 0, 180 * kDeg, 100, edges);  // looking away
  EXPECT_TRUE(std::isinf(h.range_m));
}

sonar::SonarParams clean_sonar() {
  sonar::SonarParams p;
  p.noise_sigma = 0;
  p.range_jitter_m = 0;
  p.dropout_rate = 0;
  p.false_return_rate = 0;
  return p;
}

int first_bin_over(const sonar::Frame& f, int beam, int threshold) {
  for (int i = 0; i < f.bins; ++i) {
    if (f.intensity[static_cast<std::size_t>(beam * f.bins + i)] >= threshold) return i;
  }
  return -1;
}

TEST(SonarImage, NearestObstacleOccludesTheOneBehind) {
  auto shapes = one_square();
  shapes.push_back(geometry::make_polygon({{80, -5}, {90, -5}, {90, 5}, {80, 5}}));    // behind
  shapes.push_back(geometry::make_polygon({{70, 30}, {80, 30}, {80, 40}, {70, 40}}));  // aside
  const sonar::World world(shapes);
  sonar::Emulator emu(clean_sonar());
  const auto f = emu.ping({0, 0, 0}, 0.0, world);
  const int centre = f.beams / 2;
  const double res = f.range_resolution_m;
  const int bin40 = static_cast<int>((40.0 - f.range_min_m) / res);
  EXPECT_NEAR(f.true_range_m[static_cast<std::size_t>(centre)], 40.0, 0.01);  // beam at 0.18 deg
  EXPECT_NEAR(first_bin_over(f, centre, 1), bin40, 1);
  // Nothing behind the first hit on that beam: the second square is in its shadow.
  for (int i = bin40 + f.bins / 100 + 3; i < f.bins; ++i) {
    ASSERT_EQ(f.intensity[static_cast<std::size_t>(centre * f.bins + i)], 0) << i;
  }
  // The square aside is seen on its own beams, at its own range.
  const double bearing = std::atan2(35.0, 70.0);
  const int beam = static_cast<int>((bearing + 45 * kDeg) / (90 * kDeg) * f.beams);
  EXPECT_NEAR(f.true_range_m[static_cast<std::size_t>(beam)], 70.0 / std::cos(bearing), 0.5);
  // An echo of a nearer, normal-incidence target is stronger (spreading, absorption).
  EXPECT_GT(emu.mean_echo(40, 1.0), emu.mean_echo(80, 1.0));
  EXPECT_GT(emu.mean_echo(40, 1.0), emu.mean_echo(40, 0.5));
  EXPECT_NEAR(emu.mean_echo(100, 1.0), 140.0, 1e-9);
}

TEST(SonarImage, NoiseSpeckleDropoutsAndFalseReturnsFollowTheirLaws) {
  // Additive noise alone: Rayleigh with sigma 8 has mean 8 sqrt(pi/2) and E[x^2] = 128.
  sonar::SonarParams p = clean_sonar();
  p.noise_sigma = 8.0;
  sonar::Emulator noisy(p);
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (int k = 0; k < 20; ++k) {
    const auto f = noisy.ping({0, 0, 0}, k, sonar::World{});
    for (auto px : f.intensity) {
      sum += px + 0.5;  // the image truncates to integers
      sum2 += (px + 0.5) * (px + 0.5);
      ++n;
    }
  }
  EXPECT_NEAR(sum / static_cast<double>(n), 8.0 * std::sqrt(std::numbers::pi / 2), 0.15);
  EXPECT_NEAR(sum2 / static_cast<double>(n), 128.0, 4.0);
  // Speckle: an echo's mean amplitude is E[Rayleigh(E[x^2]=1)] = sqrt(pi)/2 of its mean.
  const sonar::World wall({geometry::make_polygon({{60, -200}, {62, -200}, {62, 200}, {60, 200}})});
  sonar::SonarParams weak = clean_sonar();
  weak.echo_at_max_range = 30.0;  // far from the 255 clip
  sonar::Emulator speckled(weak);
  double echo_sum = 0;
  int echoes = 0;
  for (int k = 0; k < 200; ++k) {
    const auto f = speckled.ping({0, 0, 0}, k, wall);
    const int beam = f.beams / 2;
    const int bin = static_cast<int>((60.0 - f.range_min_m) / f.range_resolution_m);
    echo_sum += f.intensity[static_cast<std::size_t>(beam * f.bins + bin)];
    ++echoes;
  }
  const double expect = speckled.mean_echo(60, 1.0) * std::sqrt(std::numbers::pi) / 2.0;
  ASSERT_LT(expect, 100.0);
  EXPECT_NEAR(echo_sum / echoes, expect, 0.12 * expect);
  // Dropouts and false returns at their rates (the wall fills every beam).
  sonar::SonarParams d = clean_sonar();
  d.dropout_rate = 0.1;
  d.false_return_rate = 0.05;
  sonar::Emulator dropping(d);
  int dropped = 0, beams = 0, spurious = 0;
  for (int k = 0; k < 40; ++k) {
    const auto f = dropping.ping({0, 0, 0}, k, wall);
    for (int b = 0; b < f.beams; ++b) {
      const int first = first_bin_over(f, b, 1);
      const double wall_range = f.true_range_m[static_cast<std::size_t>(b)];
      const int wall_bin = static_cast<int>((wall_range - f.range_min_m) / f.range_resolution_m);
      if (first < 0 || first > wall_bin + 2) ++dropped;
      if (first >= 0 && first < wall_bin - 2) ++spurious;
      ++beams;
    }
  }
  EXPECT_NEAR(static_cast<double>(dropped) / beams, 0.1, 0.015);
  // A false return at a uniform range lands before the wall with probability ~(60-1)/99.
  EXPECT_NEAR(static_cast<double>(spurious) / beams, 0.05 * 59.0 / 99.0, 0.01);
}

TEST(SonarImage, SameSeedSameImage) {
  const sonar::World world(one_square());
  sonar::Emulator a(sonar::SonarParams{}), b(sonar::SonarParams{});
  sonar::SonarParams other;
  other.seed = 2;
  sonar::Emulator c(other);
  EXPECT_EQ(a.ping({0, 0, 0}, 0, world).intensity, b.ping({0, 0, 0}, 0, world).intensity);
  EXPECT_NE(a.ping({0, 0, 0}, 1, world).intensity, c.ping({0, 0, 0}, 1, world).intensity);
  EXPECT_NEAR(a.max_ping_rate_hz(), 7.5, 1e-12);  // 1500 / (2 x 100)
}

struct Case {
  const char* scenario;
  std::vector<Point> path;
};

scenario::Scenario load(const char* name) {
  return scenario::load_scenario(std::string(TAUT_SOURCE_DIR) + "/deploy/scenarios/" + name +
                                 ".yaml");
}

TEST(Modeller, MapsTheShippedScenariosWithinTheAccuracyThresholds) {
  const std::vector<Case> cases = {
      {"fig6a", {{0, 0}, {60, 20}, {130, 20}, {150, -20}, {150, -60}}},
      {"fig6b", {{0, 0}, {60, 20}, {130, 20}, {150, -20}, {150, -60}}},
      {"fig4_tie", {{0, 0}, {70, 0}, {70, -40}, {120, -40}}},
      {"fig5_wall", {{0, 0}, {80, 0}, {80, 120}}},
      {"basin", {{20, 0}, {90, 0}, {90, 60}, {160, 60}}},
      {"concave", {{0, 0}, {70, 0}, {90, 0}, {90, -50}}},
  };
  for (const auto& c : cases) {
    const auto r = test::fly_survey(load(c.scenario), c.path, test::Survey{});
    std::printf("[ measure ] %-9s %4d frames: %s; %zu obstacles, %zu C-obstacles\n", c.scenario,
                r.frames, mapping::to_string(r.eval).c_str(), r.map.obstacles.size(),
                r.map.c_obstacles.size());
    EXPECT_GT(r.eval.seen_points, 100u) << c.scenario;
    EXPECT_GE(r.eval.covered_fraction, 0.95) << c.scenario;
    EXPECT_LT(r.eval.false_fraction, 0.005) << c.scenario;
    EXPECT_TRUE(r.eval.unmodelled.empty()) << c.scenario << ": " << r.eval.unmodelled.front();
    EXPECT_GT(r.eval.obstacles_seen, 0) << c.scenario;
    for (const auto& o : r.map.obstacles) {
      EXPECT_EQ(geometry::validity_problem(o.shape), "") << c.scenario << " obstacle " << o.id;
    }
    for (const auto& co : r.map.c_obstacles) {
      EXPECT_EQ(geometry::validity_problem(co.shape), "") << c.scenario;
    }
  }
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

bool inside_any(const mapping::Map& m, const geometry::Point& p) {
  for (const auto& o : m.obstacles) {
    if (boost::geometry::covered_by(p, o.shape)) return true;
  }
  return false;
}

TEST(Modeller, ConcaveShapesAndOneSidedWallsDoNotSwallowFreeWater) {
  const auto u =
      test::fly_survey(load("concave"), {{0, 0}, {70, 0}, {90, 0}, {90, -50}}, test::Survey{});
  EXPECT_FALSE(inside_any(u.map, {120, 0})) << "the inside of the U, seen free, was modelled solid";
  EXPECT_TRUE(inside_any(u.map, {135.3, 0})) << "the face of the U's base is missing";
  bool any_concave = false;
  for (const auto& o : u.map.obstacles) any_concave = any_concave || !o.convex;
  EXPECT_TRUE(any_concave);
  // A long wall seen from one side stays a thin strip along its face.
  const auto w = test::fly_survey(load("fig5_wall"), {{0, 0}, {80, 0}, {80, 120}}, test::Survey{});
  double area = 0;
  for (const auto& o : w.map.obstacles) area += boost::geometry::area(o.shape);
  EXPECT_LT(area, 3.0 * 200.0) << "more than 3 m of depth along the 200 m seen";
  EXPECT_FALSE(inside_any(w.map, {97, 50}));
  EXPECT_TRUE(inside_any(w.map, {100.3, 50}));
}

TEST(Modeller, WallsAtAnAngleToTheGridStayWhole) {
  // Echo cells of a slanted wall touch only diagonally; they must make one outline, not be
  // cut into pieces with all but the largest dropped.
  for (const char* wall : {"[[80, -40], [81, -41], [141, 19], [140, 20]]",        // 45 deg
                           "[[80, -40], [80.5, -41], [140.5, -11], [140, -10]]",  // 26.6 deg
                           "[[88, -12], [89, -13], [104, 2], [103, 3]]"}) {       // 45 deg at ~95 m
    auto sc = scenario::load_scenario_text(std::string(R"(name: slant
description: "a thin slanted wall"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [200, 0]
obstacles:
  - name: wall
    points_m: )") + wall + "\n    known: false\n");
    const bool far = std::string(wall).find("[88") == 0;
    const auto r = test::fly_survey(
        sc, far ? std::vector<Point>{{0, 0}, {4, 0}} : std::vector<Point>{{0, 0}, {50, 0}},
        test::Survey{});
    std::printf("[ measure ] slanted wall %s: %s; %zu obstacles\n", wall,
                mapping::to_string(r.eval).c_str(), r.map.obstacles.size());
    EXPECT_GE(r.eval.covered_fraction, 0.95) << wall;
    EXPECT_LE(r.map.obstacles.size(), 2u) << wall;
  }
}

TEST(Modeller, FalseReturnsInOpenWaterNeverBecomeObstacles) {
  auto open = scenario::load_scenario_text(R"(name: open
description: "no obstacles"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [100, 0]
obstacles: []
)");
  test::Survey noisy;
  noisy.sonar.false_return_rate = 0.05;  // 10 x the default
  const auto r = test::fly_survey(open, {{0, 0}, {150, 0}}, noisy);
  EXPECT_TRUE(r.map.obstacles.empty()) << r.map.obstacles.size() << " false obstacles";
  EXPECT_GT(boost::geometry::area(r.map.known_area), 10000.0);
}

TEST(Modeller, CObstaclesHoldEveryPointWithinTheClearance) {
  test::Survey s;
  s.modeller.clearance_m = 6.0;
  const auto r = test::fly_survey(load("fig6a"), {{0, 0}, {60, 20}, {130, 20}}, s);
  geometry::MultiPolygon cb;
  for (const auto& c : r.map.c_obstacles) cb.push_back(c.shape);
  ASSERT_FALSE(cb.empty());
  for (const auto& o : r.map.obstacles) {
    for (const auto& q : geometry::sample_boundary(o.shape, 1.0)) {
      for (double a = 0; a < 2 * std::numbers::pi; a += 0.3) {
        const geometry::Point p(q.x() + 5.99 * std::cos(a), q.y() + 5.99 * std::sin(a));
        EXPECT_TRUE(boost::geometry::covered_by(p, cb));
      }
    }
  }
  EXPECT_EQ(r.map.clearance_m, 6.0);
}

// Issue 32, item 2 in flight: the modeller's C-obstacles keep a door between two tips open
// at 1.001 x 2 d (fine corners where a tip faces its neighbour) and close it at 0.999; an
// obstacle is regrown when its neighbour moves to or from its door, and not otherwise.
TEST(CObstacleBuilder, ADoorBetweenTwoModelledTipsStaysOpenAndFollowsItsNeighbour) {
  const double d = 10.0;
  auto diamond = [](double tip_x, int dir) {  // a tip at (tip_x, 0) pointing along dir
    const double c = tip_x - dir * 20.0;
    return geometry::make_polygon({{c - 20, 0}, {c, -8}, {c + 20, 0}, {c, 8}});
  };
  for (double f : {1.001, 0.999}) {
    const geometry::Polygon a = diamond(-f * d, 1), b = diamond(f * d, -1);
    mapping::CObstacleBuilder builder(d, 16);
    const auto cb = builder.build({{1, &a, 0.0}, {2, &b, 0.0}});
    EXPECT_EQ(cb.size(), f > 1 ? 2u : 1u) << f;
  }
  mapping::CObstacleBuilder builder(d, 16);
  const geometry::Polygon a = diamond(-1.001 * d, 1), b = diamond(1.001 * d, -1);
  const geometry::Polygon far = diamond(200.0, -1), c = diamond(-300.0, 1);
  ASSERT_EQ(builder.build({{1, &a, 0.0}, {2, &b, 0.0}, {3, &c, 0.0}}).size(), 3u);
  // Obstacle 2 moves away: obstacle 1 loses its door and is regrown with coarse corners.
  builder.build({{1, &a, 0.0}, {2, &far, 0.0}, {3, &c, 0.0}});
  EXPECT_EQ(builder.stats().regrown, 2u);
  // Nothing changes: nothing is regrown.
  builder.build({{1, &a, 0.0}, {2, &far, 0.0}, {3, &c, 0.0}});
  EXPECT_EQ(builder.stats().regrown, 0u);
}

TEST(Modeller, NavigationNoiseDegradesGracefully) {
  test::Survey s;
  s.nav_noise_m = 0.3;
  const auto r = test::fly_survey(load("fig6a"), {{0, 0}, {60, 20}, {130, 20}}, s);
  std::printf("[ measure ] fig6a with 0.3 m nav noise: %s\n", mapping::to_string(r.eval).c_str());
  EXPECT_GE(r.eval.covered_fraction, 0.9);
  EXPECT_TRUE(r.eval.unmodelled.empty());
}

TEST(Modeller, CfarDetectorMapsAsWellAsTheThreshold) {
  test::Survey s;
  s.modeller.detector = mapping::Detector::kCfar;
  const auto r = test::fly_survey(load("fig6a"), {{0, 0}, {60, 20}, {130, 20}}, s);
  std::printf("[ measure ] fig6a with CA-CFAR: %s\n", mapping::to_string(r.eval).c_str());
  EXPECT_GE(r.eval.covered_fraction, 0.95);
  EXPECT_LT(r.eval.false_fraction, 0.005);
  EXPECT_TRUE(r.eval.unmodelled.empty());
}

TEST(PoseHistory, InterpolatesPositionAndHeadingTheShortWay) {
  mapping::PoseHistory h;
  h.add(0.0, {0, 0, 3.0});
  h.add(1.0, {10, 20, -3.0});  // across +-pi
  mapping::Pose p;
  ASSERT_TRUE(h.at(0.5, p));
  EXPECT_NEAR(p.x_m, 5, 1e-12);
  EXPECT_NEAR(p.y_m, 10, 1e-12);
  EXPECT_NEAR(std::abs(p.psi_rad), std::numbers::pi, 1e-9);
  EXPECT_TRUE(h.at(1.2, p));
  EXPECT_FALSE(h.at(2.0, p));
}

}  // namespace
}  // namespace taut

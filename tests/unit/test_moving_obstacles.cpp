// Moving obstacles in the world (issue 36, part 1): the scenario's motion keys, where an
// obstacle is at a time, the judge measuring against it there, and the sonar seeing it there.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "common/config/config.hpp"
#include "common/scenario/judge.hpp"
#include "common/scenario/scenario.hpp"
#include "components/sonar/sonar_node.hpp"
#include "tests/support/scenario_text.hpp"

namespace taut {
namespace {

namespace bg = boost::geometry;
using geometry::Point;

// A 20 x 8 m ferry 150 m north of the start, crossing from west to east at 1.2 m/s.
const char* kCrossing = R"(name: crossing
description: "a ferry crosses"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [300, 0]
obstacles:
  - name: WALL
    points_m: [[100, 50], [100, 60], [110, 60], [110, 50]]
    known: false
  - name: FERRY
    points_m: [[146, -70], [154, -70], [154, -50], [146, -50]]
    known: false
    motion:
      velocity_mps: [0.0, 1.2]
)";

using test::replace;

// Loading kCrossing with `from` replaced by `to` is refused, saying `says`.
void expect_refused(const std::string& from, const std::string& to, const std::string& says) {
  const std::string e = test::scenario_error(replace(kCrossing, from, to), "m.yaml");
  EXPECT_NE(e.find(says), std::string::npos) << e;
}

TEST(MovingObstacles, AVelocityTranslatesTheOutlineFromItsPlaceAtZero) {
  const auto s = scenario::load_scenario_text(kCrossing, "m.yaml");
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_FALSE(s.obstacles[0].moving());
  ASSERT_TRUE(s.obstacles[1].moving());
  EXPECT_TRUE(s.has_moving());
  EXPECT_EQ(s.still_shapes().size(), 1u);
  EXPECT_EQ(s.moving_obstacles().size(), 1u);
  const auto at50 = s.obstacles[1].shape_at(50.0);
  geometry::Point c;
  bg::centroid(at50, c);
  EXPECT_NEAR(c.x(), 150.0, 1e-9);
  EXPECT_NEAR(c.y(), -60.0 + 60.0, 1e-9);
  EXPECT_NEAR(bg::area(at50), bg::area(s.obstacles[1].shape), 1e-9);  // translated, not grown
  // The one standing still is the same at every time.
  EXPECT_TRUE(bg::equals(s.obstacles[0].shape_at(1e5), s.obstacles[0].shape));
  const auto v = s.obstacles[1].motion.velocity_at(10.0);
  EXPECT_DOUBLE_EQ(v[0], 0.0);
  EXPECT_DOUBLE_EQ(v[1], 1.2);
}

TEST(MovingObstacles, ATrackIsLinearBetweenItsPointsAndHeldOutside) {
  const auto s =
      scenario::load_scenario_text(replace(kCrossing, "velocity_mps: [0.0, 1.2]",
                                           "track: [[10, 0, 0], [110, 0, 100], [160, 50, 100]]"),
                                   "m.yaml");
  const auto& m = s.obstacles[1].motion;
  ASSERT_TRUE(m.moving);
  auto expect_offset = [&](double t, double n, double e) {
    const auto o = m.offset_at(t);
    EXPECT_NEAR(o[0], n, 1e-9) << "t " << t;
    EXPECT_NEAR(o[1], e, 1e-9) << "t " << t;
  };
  expect_offset(0.0, 0, 0);  // held before the first point
  expect_offset(10.0, 0, 0);
  expect_offset(60.0, 0, 50);
  expect_offset(110.0, 0, 100);
  expect_offset(135.0, 25, 100);
  expect_offset(500.0, 50, 100);  // held after the last
  EXPECT_NEAR(m.velocity_at(60.0)[1], 1.0, 1e-12);
  EXPECT_NEAR(m.velocity_at(135.0)[0], 1.0, 1e-12);
  EXPECT_EQ(m.velocity_at(500.0)[0], 0.0);
  EXPECT_EQ(m.velocity_at(5.0)[1], 0.0);
}

TEST(MovingObstacles, BadMotionKeysAreRefusedWithFileLineAndKey) {
  const std::string v = "velocity_mps: [0.0, 1.2]";
  expect_refused(v, v + "\n      track: [[0, 0, 0], [1, 0, 1]]",
                 "obstacles[1].motion: obstacle 'FERRY': give velocity_mps or track (exactly one)");
  expect_refused("[0.0, 1.2]", "[1.2]",
                 "obstacles[1].motion.velocity_mps: expected [north, east] in m/s");
  expect_refused("[0.0, 1.2]", "[25, 25]",
                 "obstacle 'FERRY' moves at 35.3553 m/s, above the 30 m/s");
  expect_refused("[0.0, 1.2]", "[0.0, .nan]", "velocity_mps");
  expect_refused(
      v, "track: [[0, 0, 0], [20, 0, 5], [20, 0, 9]]",
      "obstacles[1].motion.track[2]: t_s 20 does not come after the previous point's 20");
  expect_refused(v, "track: [[0, 0, 0], [1, 0, 100]]",
                 "would move at 100 m/s from the previous point");
  expect_refused(v, "track: [[0, 0, 0]]", "a track needs at least two");
  expect_refused(v, "track: [[0, 0], [1, 0]]",
                 "obstacles[1].motion.track[0]: expected an [a, b, c] triple, got");
  expect_refused(v, "track: [[-1, 0, 0], [1, 0, 1]]", "t_s -1 is outside [0, 1e+06] s");
  expect_refused("    known: false\n    motion:\n", "    known: true\n    motion:\n",
                 "obstacles[1].known: obstacle 'FERRY' moves, so it cannot be on the prior map");
  expect_refused(v, "speed: 3", "obstacles[1].motion.speed");
  expect_refused(v, "velocity_mps: []",
                 "m.yaml:13: obstacles[1].motion: obstacle 'FERRY': give velocity_mps or track "
                 "(exactly one)");
  // A velocity of zero stands still.
  const auto s = scenario::load_scenario_text(replace(kCrossing, "[0.0, 1.2]", "[0, 0]"), "m.yaml");
  EXPECT_FALSE(s.obstacles[1].moving());
  // Without the key, the obstacles of every shipped scenario stand still (none has one).
  EXPECT_FALSE(
      scenario::load_scenario_text(
          replace(kCrossing, "    motion:\n      velocity_mps: [0.0, 1.2]\n", ""), "m.yaml")
          .has_moving());
}

// The judge against an independent check: the clearance to an obstacle moving at velocity v
// is the distance from the vehicle's position relative to it (p - v t) to its outline at 0,
// over thousands of generated cases.
TEST(MovingObstacles, TheJudgeMeasuresWhereTheObstacleIsAtThatInstant) {
  std::mt19937 rng(36);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int collisions = 0;
  for (int k = 0; k < 2000; ++k) {
    const double cx = 100 * u(rng), cy = 100 * u(rng), half = 5 + 4 * u(rng);
    scenario::Obstacle o;
    o.name = "M";
    o.shape = geometry::make_polygon(std::vector<std::array<double, 2>>{{cx - half, cy - half},
                                                                        {cx - half, cy + half},
                                                                        {cx + half, cy + half},
                                                                        {cx + half, cy - half}});
    o.motion.moving = true;
    o.motion.velocity_mps = {3 * u(rng), 3 * u(rng)};
    scenario::MissionJudge judge(scenario::TrueObstacles({}, {o}), 1.0);
    judge.set_goal({1e5, 1e5}, 1.0);
    const double t = 50 + 50 * u(rng);
    const Point p(100 * u(rng), 100 * u(rng));
    judge.check(p.x(), p.y(), t);
    const Point relative(p.x() - o.motion.velocity_mps[0] * t,
                         p.y() - o.motion.velocity_mps[1] * t);
    const double expected = bg::distance(relative, o.shape);
    ASSERT_TRUE(judge.min_clearance_m());
    ASSERT_NEAR(*judge.min_clearance_m(), expected, 1e-6) << "case " << k;
    EXPECT_EQ(judge.collided_s().has_value(), expected <= 1.0) << "case " << k;
    collisions += judge.collided_s().has_value();
  }
  EXPECT_GT(collisions, 0);  // the cases include some
}

TEST(MovingObstacles, TheJudgeTakesStillAndMovingOnesTogether) {
  const auto s = scenario::load_scenario_text(kCrossing, "m.yaml");
  scenario::MissionJudge judge(scenario::TrueObstacles::of(s), 1.0);
  judge.set_goal({300, 0}, 5.0);
  // At t = 0 the ferry's east side is 50 m west of (150, 0); at t = 41.6 s it is there.
  judge.check(150, 0, 0.0);
  EXPECT_NEAR(*judge.min_clearance_m(), 50.0, 1e-9);
  EXPECT_FALSE(judge.collided_s());
  judge.check(150, 0, 50.0 / 1.2);
  EXPECT_NEAR(*judge.min_clearance_m(), 0.0, 1e-9);
  ASSERT_TRUE(judge.collided_s());
  EXPECT_NEAR(*judge.collided_s(), 50.0 / 1.2, 1e-12);
  // The still wall is measured as before.
  scenario::MissionJudge still(scenario::TrueObstacles::of(s), 1.0);
  still.set_goal({300, 0}, 5.0);
  still.check(105, 40, 0.0);
  EXPECT_NEAR(*still.min_clearance_m(), 10.0, 1e-9);
}

// The first echo's range on the middle beam of a noise-free ping from the origin, heading
// north.
double centre_echo_range(components::SonarNode& node, double t) {
  msg::VehicleState st;
  st.header().stamp_s(t);
  st.truth().x_m(0);
  st.truth().y_m(0);
  st.truth().psi_rad(0);
  node.on_state(st);
  runtime::Status status;
  msg::SonarImage img;
  EXPECT_TRUE(node.step(status, t, img));
  const std::size_t beams = img.beam_count(), bins = img.bin_count();
  const std::size_t beam = beams / 2;
  for (std::size_t b = 0; b < bins; ++b) {
    if (img.intensity()[beam * bins + b] > 0) {
      return img.range_min_m() + (static_cast<double>(b) + 0.5) * img.range_resolution_m();
    }
  }
  return -1;
}

TEST(MovingObstacles, TheSonarSeesAnObstacleWhereItIsAtThePing) {
  // A wide target 60 m ahead, closing at 1 m/s along the beam: at t = 20 s it is 40 m ahead.
  const auto s = scenario::load_scenario_text(R"(name: closing
description: "closing"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [300, 0]
obstacles:
  - name: TARGET
    points_m: [[60, -30], [70, -30], [70, 30], [60, 30]]
    known: false
    motion:
      velocity_mps: [-1.0, 0.0]
)",
                                              "c.yaml");
  components::SonarComponentParams p;
  p.sonar.noise_sigma = 0;
  p.sonar.range_jitter_m = 0;
  p.sonar.dropout_rate = 0;
  p.sonar.false_return_rate = 0;
  components::SonarNode node(p, s.still_shapes(), s.moving_obstacles());
  runtime::Status st;
  node.start(st);
  const double res = p.sonar.range_max_m / p.sonar.bins;
  EXPECT_NEAR(centre_echo_range(node, 0.0), 60.0, 2 * res);
  EXPECT_NEAR(centre_echo_range(node, 20.0), 40.0, 2 * res);
  EXPECT_NEAR(centre_echo_range(node, 45.0), 15.0, 2 * res);
}

}  // namespace
}  // namespace taut

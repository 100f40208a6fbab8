// The vehicle simulator's checkpoint: a restarted simulator continues the flight (position,
// motion, drift and the judged mission) instead of starting again at the scenario's start,
// and a damaged checkpoint is refused by file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "components/vehicle/checkpoint.hpp"

namespace taut::components {
namespace {

msg::ActuatorCommand full_ahead() {
  msg::ActuatorCommand c;
  c.thrust_n(10.0);
  c.rudder_rad(0.0);
  return c;
}

msg::MissionGoal goal() {
  msg::MissionGoal g;
  g.header().stamp_s(0.5);
  g.goal_m().x(300);
  g.goal_m().y(0);
  g.goal_tolerance_m(5);
  return g;
}

// Flies `node` with a steady command from `from` to `to` seconds, as the component does.
msg::VehicleState fly(VehicleNode& node, runtime::Status& st, double from, double to) {
  msg::VehicleState out;
  for (double t = from; t <= to + 1e-9; t += 0.05) {
    node.on_command(full_ahead(), st, t);
    out = node.step(st, t);
  }
  return out;
}

VehicleParams params() {
  VehicleParams p;
  p.start.x_m = -20;
  p.start.speed_mps = 1.0;
  return p;
}

TEST(VehicleCheckpoint, ARestartedSimulatorContinuesTheFlight) {
  runtime::Status st;
  // One obstacle 2 m from the track's start: the first simulator records a near pass.
  geometry::MultiPolygon wall;
  geometry::bg::read_wkt("MULTIPOLYGON(((-21 2,-19 2,-19 4,-21 4,-21 2)))", wall);
  VehicleNode first(params(), wall);
  first.start(st, 0.0);
  first.on_goal(goal());
  const msg::VehicleState before = fly(first, st, 0.0, 20.0);
  ASSERT_GT(std::hypot(before.truth().x_m() + 20, before.truth().y_m()), 10.0);

  const VehicleCheckpoint saved = parse_checkpoint(checkpoint_text(first.checkpoint()), "t");
  EXPECT_DOUBLE_EQ(saved.truth.x_m, first.checkpoint().truth.x_m);
  EXPECT_DOUBLE_EQ(saved.truth.r_radps, first.checkpoint().truth.r_radps);
  ASSERT_TRUE(saved.judge.min_clearance_m.has_value());

  VehicleNode second(params(), wall);
  second.start(st, 20.2);
  second.resume(saved);
  second.on_goal(goal());  // the goal again, as a late joiner receives it: not a new mission
  const msg::VehicleState after = second.step(st, 20.2);
  // 0.2 s of coasting from where the first one was, not back at the start.
  const double moved = std::hypot(after.truth().x_m() - before.truth().x_m(),
                                  after.truth().y_m() - before.truth().y_m());
  EXPECT_LT(moved, 0.5);
  EXPECT_GT(moved, 0.05);
  EXPECT_DOUBLE_EQ(after.min_clearance_m(), before.min_clearance_m());
  EXPECT_DOUBLE_EQ(after.goal_stamp_s(), 0.5);
}

// The judge's hold distance (station keeping after the goal) survives a restart, and is none
// before the goal was reached.
TEST(VehicleCheckpoint, KeepsTheHoldDistanceOfTheJudge) {
  VehicleCheckpoint c;
  c.judge.has_goal = true;
  c.judge.tolerance_m = 5;
  c.judge.reached_s = 412.5;
  c.judge.hold_m = 4.75;
  const std::string text = checkpoint_text(c);
  EXPECT_NE(text.find("\nhold_m 4.75\n"), std::string::npos) << text;
  const VehicleCheckpoint back = parse_checkpoint(text, "t");
  ASSERT_TRUE(back.judge.hold_m.has_value());
  EXPECT_DOUBLE_EQ(*back.judge.hold_m, 4.75);
  c.judge.hold_m.reset();
  EXPECT_FALSE(parse_checkpoint(checkpoint_text(c), "t").judge.hold_m.has_value());
}

TEST(VehicleCheckpoint, RoundTripsThroughAFileAndAnAbsentFileIsNone) {
  const auto dir = std::filesystem::temp_directory_path() / "taut-checkpoint-test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "vehicle.checkpoint").string();
  std::filesystem::remove(path);
  EXPECT_FALSE(load_checkpoint(path).has_value());
  VehicleCheckpoint c;
  c.sim_s = 12.5;
  c.truth.x_m = 132.25;
  c.truth.y_m = 34.0;
  c.judge.has_goal = true;
  c.judge.collided_s = 11.0;
  save_checkpoint(path, c);
  const auto back = load_checkpoint(path);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->truth.x_m, 132.25);
  EXPECT_EQ(back->judge.collided_s, 11.0);
  EXPECT_FALSE(back->judge.reached_s.has_value());
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(VehicleCheckpoint, ADamagedCheckpointIsRefusedByLineAndKey) {
  const std::string good = checkpoint_text(VehicleCheckpoint{});
  auto error = [](const std::string& text) {
    try {
      parse_checkpoint(text, "run/vehicle.checkpoint");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error(""), "run/vehicle.checkpoint:1: empty file");
  EXPECT_NE(error("hello\n").find(":1: not a taut-vehicle checkpoint"), std::string::npos);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  EXPECT_EQ(error(replaced("x_m 0", "x_m nan")),
            "run/vehicle.checkpoint:3: x_m: expected a finite number, got 'nan'");
  EXPECT_EQ(error(replaced("y_m 0", "y_m 1e999")),
            "run/vehicle.checkpoint:4: y_m: expected a finite number, got '1e999'");
  EXPECT_EQ(error(replaced("sim_s 0", "sim_s none")),
            "run/vehicle.checkpoint:2: sim_s: expected a finite number, got 'none'");
  EXPECT_EQ(error(replaced("x_m 0", "z_m 0")), "run/vehicle.checkpoint:3: unknown key 'z_m'");
  EXPECT_EQ(error(replaced("y_m 0", "x_m 0")),
            "run/vehicle.checkpoint:4: x_m: given twice (first on line 3)");
  const std::string cut = good.substr(0, good.find("reached_s"));
  EXPECT_NE(error(cut).find("missing key 'reached_s'"), std::string::npos) << error(cut);
  EXPECT_EQ(error(good), "accepted");
}

}  // namespace
}  // namespace taut::components

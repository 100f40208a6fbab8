// Component nodes without DDS (the logic the taut-* processes and `taut sim` share), and the
// shipped deploy/ files.
#include <gtest/gtest.h>

#include <filesystem>

#include "common/launch/system.hpp"
#include "common/scenario/mission.hpp"
#include "components/planner/planner_node.hpp"

namespace taut::components {
namespace {

msg::VehicleState state_at(double x, double y, double t) {
  msg::VehicleState s;
  s.header().stamp_s(t);
  s.nav().x_m(x);
  s.nav().y_m(y);
  s.truth().x_m(x);
  s.truth().y_m(y);
  return s;
}

msg::MissionGoal goal_to(double x, double y) {
  msg::MissionGoal g;
  g.goal_m().x(x);
  g.goal_m().y(y);
  g.goal_tolerance_m(5);
  g.desired_speed_mps(1.5);
  g.clearance_m(40);
  return g;
}

// Once the goal is reached the mission is complete: a vehicle that coasts out of the
// tolerance afterwards is not sent back; a new MissionGoal starts a new mission.
TEST(PlannerNode, GoalReachedIsLatchedUntilTheNextGoal) {
  PlannerNode node(PlannerComponentParams{});
  runtime::Status st;
  node.start(st);
  double source = 0;
  EXPECT_EQ(node.step(st, 0.0, source).status(), msg::PATH_NO_GOAL);
  node.on_goal(goal_to(100, 0));
  node.on_state(state_at(0, 0, 0.1));
  EXPECT_EQ(node.step(st, 0.1, source).status(), msg::PATH_OK);
  node.on_state(state_at(97, 0, 60));
  EXPECT_EQ(node.step(st, 60, source).status(), msg::PATH_GOAL_REACHED);
  node.on_state(state_at(115, 10, 70));  // coasted 18 m past
  const auto after = node.step(st, 70, source);
  EXPECT_EQ(after.status(), msg::PATH_GOAL_REACHED);
  EXPECT_EQ(after.desired_speed_mps(), 0.0);
  EXPECT_EQ(st.mode(), "GOAL_REACHED");
  node.on_goal(goal_to(300, 0));
  EXPECT_EQ(node.step(st, 71, source).status(), msg::PATH_OK);
}

}  // namespace
}  // namespace taut::components

// Every shipped system description and mission loads, and each system's machines expand to
// their processes.
namespace taut {
namespace {
TEST(ShippedFiles, SystemsAndMissionsLoad) {
  namespace fs = std::filesystem;
  int systems = 0, missions = 0;
  for (const auto& e : fs::directory_iterator(std::string(TAUT_SOURCE_DIR) + "/deploy/systems")) {
    const auto s = launch::load_system(e.path().string());
    for (const auto& m : s.params.machines) {
      launch::LaunchOptions o;
      o.machine = m.name;
      EXPECT_EQ(launch::machine_children(s, o).size(),
                m.components.size() + (s.params.discovery.mode == "server" &&
                                               s.params.discovery.server_machine == m.name ? 1u : 0u))
          << e.path();
    }
    ++systems;
  }
  for (const auto& e : fs::directory_iterator(std::string(TAUT_SOURCE_DIR) + "/deploy/missions")) {
    const auto m = scenario::load_mission(e.path().string());
    EXPECT_FALSE(m.scenario.name.empty()) << e.path();
    ++missions;
  }
  EXPECT_GE(systems, 2);
  EXPECT_GE(missions, 7);
}
}  // namespace
}  // namespace taut

// Contacts (idl/contact.idl): moving obstacles reported from outside the sonar, refused when
// malformed, kept newest per id until their timeout; the modeller takes their echoes as
// theirs; `taut sim --contacts` flies an encounter against where the vessel will be.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/mapping/modeller.hpp"
#include "common/scenario/mission.hpp"
#include "common/summaries/run_analysis.hpp"
#include "components/common/contacts.hpp"
#include "components/planner/conversions.hpp"
#include "components/vehicle/vehicle_node.hpp"
#include "tools/harness/simulation.hpp"

namespace taut {
namespace {

namespace bg = boost::geometry;

msg::Contact contact(const std::string& id, double stamp) {
  msg::Contact c;
  c.header().stamp_s(stamp);
  c.id(id);
  c.position_m().x(100);
  c.position_m().y(-50);
  c.velocity_mps().x(0);
  c.velocity_mps().y(1.2);
  c.radius_m(10);
  c.timeout_s(10);
  return c;
}

TEST(Contacts, MalformedReportsAreRefusedWithWhatIsWrong) {
  EXPECT_EQ(components::invalid_contact(contact("FERRY", 5)), "");
  auto c = contact("", 5);
  EXPECT_EQ(components::invalid_contact(c), "id: expected 1 to 64 characters");
  c = contact(std::string(65, 'x'), 5);
  EXPECT_EQ(components::invalid_contact(c), "id: expected 1 to 64 characters");
  c = contact("F", 5);
  c.velocity_mps().x(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(components::invalid_contact(c), "a number is not finite");
  c = contact("F", std::numeric_limits<double>::infinity());
  EXPECT_EQ(components::invalid_contact(c), "a number is not finite");
  c = contact("F", 5);
  c.velocity_mps().x(40);
  EXPECT_NE(components::invalid_contact(c).find("above the 30 m/s a contact may move"),
            std::string::npos);
  c = contact("F", 5);
  c.radius_m(0);
  EXPECT_EQ(components::invalid_contact(c), "radius_m: expected (0, 10000] m");
  c = contact("F", 5);
  c.position_sigma_m(-1);
  EXPECT_EQ(components::invalid_contact(c), "a sigma is negative");
  c = contact("F", 5);
  c.timeout_s(0);
  EXPECT_EQ(components::invalid_contact(c), "timeout_s: expected (0, 3600] s");
  // A bow tie for an outline.
  c = contact("F", 5);
  for (auto [x, y] : {std::pair{0.0, 0.0}, {10.0, 10.0}, {10.0, 0.0}, {0.0, 10.0}}) {
    msg::Vec2 v;
    v.x(x);
    v.y(y);
    c.outline().points().push_back(v);
  }
  EXPECT_EQ(components::invalid_contact(c).rfind("outline: ", 0), 0u)
      << components::invalid_contact(c);
}

TEST(Contacts, AContactWithoutAnOutlineIsADiscThatHoldsItsRadius) {
  const auto shape = components::contact_shape(contact("F", 5));
  EXPECT_TRUE(bg::is_valid(shape));
  EXPECT_GT(bg::area(shape), M_PI * 100);  // circumscribed: holds the whole disc
  EXPECT_LT(bg::area(shape), M_PI * 100 * 1.03);
  EXPECT_TRUE(bg::covered_by(geometry::Point(100, -40 + 1e-9), shape));
}

TEST(Contacts, TheBookKeepsTheNewestReportPerIdUntilItsTimeout) {
  components::ContactBook book;
  book.take(contact("A", 10));
  book.take(contact("A", 8));  // older: ignored
  book.take(contact("B", 9));
  ASSERT_EQ(book.contacts().size(), 2u);
  EXPECT_EQ(book.contacts().at("A").header().stamp_s(), 10);
  book.expire(19.5);  // B's report is 10.5 s old
  ASSERT_EQ(book.contacts().size(), 1u);
  EXPECT_EQ(book.contacts().count("A"), 1u);
  book.expire(20.5);
  EXPECT_TRUE(book.empty());
}

TEST(Contacts, EchoesInsideAMaskAreNotTakenAsEvidence) {
  mapping::Detections d;
  for (double x : {10.0, 50.0, 90.0}) {
    d.points.emplace_back(x, 0.0);
    d.beams.push_back(static_cast<int>(x));
    d.ranges_m.push_back(x);
  }
  std::vector<geometry::Polygon> masks{geometry::make_polygon(
      std::vector<std::array<double, 2>>{{40, -5}, {40, 5}, {60, 5}, {60, -5}})};
  EXPECT_EQ(mapping::Modeller::drop_masked(d, masks), 1u);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.beams, (std::vector<int>{10, 90}));
  EXPECT_EQ(d.ranges_m, (std::vector<double>{10, 90}));
}

// deploy/missions/crossing.yaml: a vessel crosses the track at 1.2 m/s. Flown on the sonar
// alone the vehicle chases its smear and comes within 6.3 m of it (eb577c8); with the vessel
// reporting itself, the clearance holds and no trail of cells is left behind it.
TEST(Contacts, ACrossingFlownWithTheVesselsReportsKeepsTheClearance) {
  const auto m =
      scenario::load_mission(std::string(TAUT_SOURCE_DIR) + "/deploy/missions/crossing.yaml");
  harness::SimOptions o;
  o.contacts = true;
  o.record_pings = false;
  const harness::SimResult r = harness::simulate(m, o);
  ASSERT_EQ(r.outcome, harness::Outcome::kGoalReached) << r.reason;
  const auto s = analysis::summarize_run(r.data, m);
  std::printf("[ measure ] crossing with contacts: %.1f s, %.1f m, clearance %.2f m\n",
              s.travel_time_s, s.path_length_m, s.min_clearance_m);
  EXPECT_GE(s.min_clearance_m, s.required_clearance_m);
  EXPECT_TRUE(s.clearance_ok);
  // No confirmed obstacle in the last map where the vessel went (it is the only obstacle).
  EXPECT_TRUE(r.data.last_map.obstacles().empty())
      << r.data.last_map.obstacles().size() << " obstacles modelled";
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

// The simulated AIS receiver (taut-vehicle's contacts.report, and `taut sim --contacts`): each
// moving obstacle where it truly is, every period, a report the planner takes; nothing when
// off, and nothing of the obstacles that stand still.
TEST(Contacts, TheVehicleSimulatorReportsEachMovingObstacleWhereItIs) {
  const auto m =
      scenario::load_mission(std::string(TAUT_SOURCE_DIR) + "/deploy/missions/crossing.yaml");
  components::VehicleParams p;
  components::VehicleNode off(p, scenario::TrueObstacles::of(m.scenario));
  EXPECT_TRUE(off.contacts_due(0.0).empty());
  p.contacts.report = true;
  p.contacts.period_s = 2.0;
  components::VehicleNode on(p, scenario::TrueObstacles::of(m.scenario));
  const auto moving = m.scenario.moving_obstacles();
  ASSERT_EQ(moving.size(), 1u);
  std::vector<double> reported_at;
  for (int step = 0; step <= 201; ++step) {  // 0 to 10.05 s at 20 Hz
    const double t = step * 0.05;
    for (const auto& c : on.contacts_due(t)) {
      reported_at.push_back(t);
      EXPECT_EQ(c.id(), moving[0].name);
      EXPECT_EQ(components::invalid_contact(c), "");
      EXPECT_DOUBLE_EQ(c.timeout_s(), 20.0);
      // Its outline is the true one at t; its velocity the truth's.
      const auto truth = moving[0].shape_at(t);
      EXPECT_NEAR(bg::area(components::contact_shape(c)), bg::area(truth), 1e-9);
      geometry::Point centre;
      bg::centroid(truth, centre);
      EXPECT_NEAR(c.position_m().x(), centre.x(), 1e-9);
      EXPECT_NEAR(c.position_m().y(), centre.y(), 1e-9);
      const auto v = moving[0].motion.velocity_at(t);
      EXPECT_EQ(c.velocity_mps().x(), v[0]);
      EXPECT_EQ(c.velocity_mps().y(), v[1]);
    }
  }
  ASSERT_EQ(reported_at.size(), 6u);  // t = 0, 2, 4, 6, 8, 10
  for (std::size_t i = 1; i < reported_at.size(); ++i) {
    EXPECT_NEAR(reported_at[i] - reported_at[i - 1], 2.0, 0.051);
  }
}

}  // namespace
}  // namespace taut

namespace taut {
namespace {

// The same crossing on the sonar alone, with the modeller's tracker on (track_moving): the
// vessel becomes a moving track, is planned against where it will be, and the clearance holds.
// (Without the tracker: 849.6 s, 6.26 m, FAIL.) Not yet held: a piece of its echoes the track
// did not claim (its trailing end, seen close) is left as a standing obstacle; counted here.
TEST(Contacts, ACrossingFlownOnTheSonarWithTheTrackerKeepsTheClearance) {
  const auto m =
      scenario::load_mission(std::string(TAUT_SOURCE_DIR) + "/deploy/missions/crossing.yaml");
  harness::SimOptions o;
  o.record_pings = false;
  o.config_files["modeller"] =
      std::string(TAUT_SOURCE_DIR) + "/deploy/config/modeller-track-moving.yaml";
  const harness::SimResult r = harness::simulate(m, o);
  ASSERT_EQ(r.outcome, harness::Outcome::kGoalReached) << r.reason;
  const auto s = analysis::summarize_run(r.data, m);
  int standing = 0;
  for (const auto& ob : r.data.last_map.obstacles()) standing += ob.moving() ? 0 : 1;
  std::printf(
      "[ measure ] crossing on the sonar, tracked: %.1f s, %.1f m, clearance %.2f m; %d standing "
      "obstacles left in the last map (the vessel is the only obstacle)\n",
      s.travel_time_s, s.path_length_m, s.min_clearance_m, standing);
  EXPECT_TRUE(s.clearance_ok);
  EXPECT_GE(s.min_clearance_m, s.required_clearance_m);
  // The flight without the tracker chased the smear for 1,023 m.
  EXPECT_LT(s.path_length_m, 450.0);
}

// A map's moving obstacles go to the planner as moving (with their velocity and sigmas), not
// as standing ones; one with a speed no contact may have is left out, and said why.
TEST(Contacts, AMapsMovingObstaclesArePlannedAsMovingAndBadOnesAreLeftOut) {
  msg::ObstacleMap map;
  msg::Obstacle still, moving;
  still.shape(components::to_msg(geometry::make_polygon({{50, -5}, {60, -5}, {60, 5}, {50, 5}})));
  moving = still;
  moving.moving(true);
  moving.velocity_mps().y(1.2);
  moving.velocity_cov_nn(0.01);
  moving.velocity_cov_ee(0.04);
  moving.position_sigma_m(0.5);
  moving.stamp_s(12.0);
  map.obstacles({still, moving});
  planning::Problem pr;
  std::vector<planning::MovingObstacle> tracks;
  components::from_msg(map, pr, tracks);
  EXPECT_EQ(pr.obstacles.size(), 1u);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].velocity_mps[1], 1.2);
  EXPECT_DOUBLE_EQ(tracks[0].velocity_sigma_mps, 0.2);
  EXPECT_EQ(tracks[0].stamp_s, 12.0);
  EXPECT_EQ(tracks[0].position_sigma_m, 0.5);
  moving.velocity_mps().y(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(components::moving_problem(moving), "a speed above 30 m/s or not a number");
  moving.velocity_mps().y(1.0);
  moving.velocity_cov_ne(1.0);  // |cov_ne| above sqrt(nn ee): not a covariance
  EXPECT_NE(components::moving_problem(moving).find("covariance"), std::string::npos);
  map.obstacles({still, moving});
  components::from_msg(map, pr, tracks);
  EXPECT_TRUE(tracks.empty());
  EXPECT_EQ(pr.obstacles.size(), 1u);
}

}  // namespace
}  // namespace taut

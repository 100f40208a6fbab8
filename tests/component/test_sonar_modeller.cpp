// taut-sonar and taut-modeller as real processes over DDS, driven by this test publishing a
// scripted VehicleState: the ObstacleMap they produce passes the accuracy thresholds on the
// Fig. 6(a) scenario, one map per sonar frame, stamped with the ping it used.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "common/clock/clock.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/geometry/geometry.hpp"
#include "components/common/polygon_msgs.hpp"
#include "dds_fixture.hpp"
#include "tests/support/sonar_sim.hpp"

namespace taut {
namespace {
using test::Process;

using components::from_msg;

TEST(SonarModeller, ObstacleMapOverDdsPassesTheAccuracyThresholds) {
  constexpr double kWarp = 8.0;
  const int domain = test::private_domain(23);
  const double epoch = test::epoch_now();
  const runtime::Clock clock(kWarp, epoch);
  auto participant = test::test_participant(domain, kWarp);
  dds::Writer<msg::VehicleState> states(*participant, dds::topics::kVehicleState);
  // This test's readers keep everything (deep history), so every count below is exact.
  auto deep = [&](const dds::TopicSpec& spec) {
    auto q = participant->reader_qos(spec);
    q.history().depth = 100000;
    return q;
  };
  const auto map_qos = deep(dds::topics::kObstacleMap);
  const auto image_qos = deep(dds::topics::kSonarImage);
  dds::Reader<msg::ObstacleMap> maps(*participant, dds::topics::kObstacleMap, {{}, {}, &map_qos});
  dds::Reader<msg::SonarImage> images(*participant, dds::topics::kSonarImage, {{}, {}, &image_qos});
  dds::Reader<msg::Health> health(*participant, dds::topics::kHealth);
  auto start = [&](const std::string& name) {
    return std::make_unique<Process>(
        std::vector<std::string>{test::bin(name), "--domain", std::to_string(domain), "--warp",
                                 std::to_string(kWarp), "--epoch", std::to_string(epoch)});
  };
  auto sonar = start("taut-sonar");        // example config: fig6a, 15 Hz, 256 x 500
  auto modeller = start("taut-modeller");  // example config: d_c 5 m
  // Wait until both are up (their readers matched our writer), then fly the path.
  ASSERT_TRUE(test::wait_until([&] { return states.counters().matched >= 2; }, 20.0))
      << sonar->err() << modeller->err();

  const std::vector<geometry::Point> path{{0, 0}, {60, 20}, {100, 20}};
  const double speed = 1.5;
  std::vector<std::pair<double, sonar::Pose>> flown;  // (sim time, pose) as published
  std::vector<msg::ObstacleMap> got;
  std::vector<msg::SonarImage> imgs;
  const double t0 = clock.now();
  double next = t0;
  for (std::size_t w = 0; w + 1 < path.size(); ++w) {
    const auto& a = path[w];
    const auto& b = path[w + 1];
    const double len = std::hypot(b.x() - a.x(), b.y() - a.y());
    const double psi = std::atan2(b.y() - a.y(), b.x() - a.x());
    const double leg_start = next;
    while (true) {
      const double s = speed * (next - leg_start);
      if (s > len) break;
      msg::VehicleState st;
      const double x = a.x() + s * std::cos(psi), y = a.y() + s * std::sin(psi);
      st.nav().x_m(x);
      st.nav().y_m(y);
      st.nav().psi_rad(psi);
      st.truth() = st.nav();
      st.u_mps(speed);
      st.ground_velocity_mps().x(speed * std::cos(psi));
      st.ground_velocity_mps().y(speed * std::sin(psi));
      std::this_thread::sleep_until(clock.to_wall(next));
      states.write(st, next, next, next);
      flown.push_back({next, {x, y, psi}});
      maps.take(got, clock.now());
      images.take(imgs, clock.now());
      next += 0.05;  // 20 Hz
    }
  }
  test::wait_until(
      [&] {
        maps.take(got, clock.now());
        images.take(imgs, clock.now());
        return !imgs.empty() && !got.empty() &&
               got.back().header().source_stamp_s() >= imgs.back().ping_stamp_s();
      },
      2.0);
  ASSERT_FALSE(got.empty()) << modeller->err();
  std::printf(
      "[ measure ] over DDS at warp %.0f: %zu sonar images, %zu obstacle maps in %.0f s (sim)\n",
      kWarp, imgs.size(), got.size(), clock.now() - t0);
  // One map per frame from the modeller's first map on (earlier pings may predate its match).
  // A frame its KEEP_LAST reader overwrote under load is counted in its Health, never lost
  // silently: maps + overwritten = frames.
  const double first = got.front().header().source_stamp_s();
  const auto frames_since = std::count_if(imgs.begin(), imgs.end(), [&](const msg::SonarImage& i) {
    return i.ping_stamp_s() >= first && i.ping_stamp_s() <= got.back().header().source_stamp_s();
  });
  std::vector<msg::Health> hs;
  // Wait for a Health sample that accounts for every frame: overwrites are counted when the
  // modeller next takes its reader, and published with its next Health.
  test::wait_until(
      [&] {
        health.take(hs, clock.now());
        return test::health_counter(hs, "taut-modeller", runtime::Counter::kFrames) >=
                   static_cast<long>(got.size()) &&
               got.size() +
                       static_cast<std::size_t>(
                           std::max(0L,
                                    test::health_counter(hs, "taut-modeller",
                                                         runtime::Counter::kFramesOverwritten)) +
                           std::max(0L, test::health_counter(hs, "taut-modeller",
                                                             runtime::Counter::kNoPoseForPing))) >=
                   static_cast<std::size_t>(frames_since);
      },
      5.0);
  // A frame is mapped, or overwritten in the reader, or skipped for want of a pose at its
  // ping (navigation more than max_pose_gap_s away under load): the last two are counted.
  const long overwritten =
      test::health_counter(hs, "taut-modeller", runtime::Counter::kFramesOverwritten) +
      std::max(0L, test::health_counter(hs, "taut-modeller", runtime::Counter::kNoPoseForPing));
  ASSERT_GE(overwritten, 0) << "no Health from the modeller after the last map";
  std::printf(
      "[ measure ] %zu frames since the first map: %zu maps, %ld overwritten or without pose under "
      "load\n",
      static_cast<std::size_t>(frames_since), got.size(), overwritten);
  // The counters run from the modeller's start, so they may also count frames before the
  // first map: every frame in the window is mapped or counted, none lost silently.
  EXPECT_LE(static_cast<std::size_t>(frames_since),
            got.size() + static_cast<std::size_t>(overwritten))
      << "frames neither mapped nor counted";
  EXPECT_LT(overwritten, frames_since / 20) << "more than 5 % of the frames overwritten";
  for (std::size_t i = 1; i < got.size(); ++i) {
    EXPECT_GE(got[i].map_version(), got[i - 1].map_version());
    EXPECT_LE(got[i].header().source_stamp_s(), got[i].header().stamp_s());
  }

  // The seen true boundary: the emulator's geometry along the flown path at the ping times.
  const auto sc =
      scenario::load_scenario(std::string(TAUT_SOURCE_DIR) + "/deploy/scenarios/fig6a.yaml");
  sonar::Emulator emu(sonar::SonarParams{});
  const sonar::World world(test::shapes(sc, false));
  mapping::SeenBoundary seen;
  for (const auto& img : imgs) {
    auto it = std::lower_bound(flown.begin(), flown.end(), img.ping_stamp_s(),
                               [](const auto& f, double t) { return f.first < t; });
    if (it == flown.end()) continue;
    const auto f = emu.ping(it->second, img.ping_stamp_s(), world);
    for (int k = 0; k < f.beams; ++k) {
      const auto kb = static_cast<std::size_t>(k);
      if (f.true_echo_mean[kb] < 50.0) continue;
      const double bearing = it->second.psi_rad + static_cast<double>(f.beam_angles_rad[kb]);
      seen.add({it->second.x_m + f.true_range_m[kb] * std::cos(bearing),
                it->second.y_m + f.true_range_m[kb] * std::sin(bearing)});
    }
  }
  mapping::Map map;
  for (const auto& o : got.back().obstacles()) {
    mapping::ModelledObstacle mo;
    mo.id = o.id();
    mo.shape = from_msg(o.shape());
    EXPECT_GT(geometry::signed_area([&] {
                std::vector<std::array<double, 2>> pts;
                for (const auto& v : o.shape().outer().points()) pts.push_back({v.x(), v.y()});
                return pts;
              }()),
              0.0)
        << "outer rings run counter-clockwise in (north, east)";
    map.obstacles.push_back(std::move(mo));
  }
  for (const auto& k : got.back().known_area()) map.known_area.push_back(from_msg(k));
  std::vector<mapping::TruthObstacle> truth;
  for (const auto& o : sc.obstacles) truth.push_back({o.name, o.shape});
  const auto eval = mapping::evaluate(map, truth, seen.points());
  std::printf("[ measure ] fig6a over DDS: %s; %zu obstacles, %zu C-obstacles\n",
              mapping::to_string(eval).c_str(), got.back().obstacles().size(),
              got.back().c_obstacles().size());
  EXPECT_GT(eval.seen_points, 100u);
  EXPECT_GE(eval.covered_fraction, 0.95);
  EXPECT_LT(eval.false_fraction, 0.005);
  EXPECT_TRUE(eval.unmodelled.empty());
  EXPECT_FALSE(got.back().c_obstacles().empty());
  EXPECT_EQ(got.back().clearance_m(), geometry::kDefaultClearanceM);  // no goal yet
}

}  // namespace
}  // namespace taut

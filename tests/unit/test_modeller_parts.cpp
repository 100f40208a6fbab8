// The modeller's parts one at a time (common/mapping: detection, evidence_grid, outline,
// known_area), each against values worked out by hand from its contract.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/mapping/cell_key.hpp"
#include "common/mapping/detection.hpp"
#include "common/mapping/evidence_grid.hpp"
#include "common/mapping/known_area.hpp"
#include "common/mapping/modeller.hpp"
#include "common/mapping/outline.hpp"

namespace taut::mapping {
namespace {
namespace bg = boost::geometry;
using geometry::Point;

// A frame of `beams` beams over 90 deg, 0.1 m bins from 1 m, every amplitude `floor`.
struct TestFrame {
  int beams, bins;
  std::vector<float> angles;
  std::vector<std::uint8_t> amplitude;
  TestFrame(int b, int n, std::uint8_t floor) : beams(b), bins(n), amplitude(b * n, floor) {
    for (int i = 0; i < b; ++i)
      angles.push_back(
          static_cast<float>(-std::numbers::pi / 4 + std::numbers::pi / 2 * i / (b - 1)));
  }
  std::uint8_t& at(int beam, int bin) { return amplitude[beam * bins + bin]; }
  SonarScan scan() const {
    SonarScan s;
    s.beams = beams;
    s.bins = bins;
    s.range_min_m = 1.0;
    s.range_resolution_m = 0.1;
    s.range_max_m = 1.0 + 0.1 * bins;
    s.fov_rad = std::numbers::pi / 2;
    s.beam_angles_rad = angles.data();
    s.intensity = amplitude.data();
    return s;
  }
};

std::vector<std::int64_t> cells(const std::vector<std::array<int, 2>>& xy) {
  std::vector<std::int64_t> out;
  for (const auto& c : xy) out.push_back(key_of(c[0], c[1]));
  return out;
}

TEST(Detection, TheThresholdFindsAnEchoWhereItsRunBegins) {
  TestFrame f(9, 200, 0);
  for (int bin = 80; bin < 85; ++bin) f.at(4, bin) = 200;  // one run on the middle beam
  ModellerParams p;
  p.detector = Detector::kThreshold;
  p.threshold = 100;
  Detections d;
  const Pose pose{10.0, 20.0, std::numbers::pi / 2};
  detect(p, f.scan(), pose, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.beams[0], 4);
  EXPECT_DOUBLE_EQ(d.ranges_m[0], 1.0 + 80.5 * 0.1);
  // Straight ahead along the heading (east): (10, 20 + r).
  EXPECT_NEAR(d.points[0].x(), 10.0, 1e-9);
  EXPECT_NEAR(d.points[0].y(), 20.0 + 9.05, 1e-9);
}

TEST(Detection, CfarFindsASpikeOverItsNeighboursAndStatesItsFalseAlarmRate) {
  TestFrame f(5, 200, 10);
  f.at(2, 120) = 120;  // 12 x the training mean
  f.at(0, 50) = 40;    // 4 x: below the scale of 5
  ModellerParams p;    // cfar, scale 5, 8 training and 2 guard bins each side
  Detections d;
  detect(p, f.scan(), Pose{}, d);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.beams[0], 2);
  EXPECT_DOUBLE_EQ(d.ranges_m[0], 1.0 + 120.5 * 0.1);
  const double n = 16, ratio = 25.0 * std::numbers::pi / 4.0;
  EXPECT_NEAR(d.false_alarm_bin, std::max(std::pow(1 + ratio / n, -n), p.false_alarm_floor), 1e-15);
}

TEST(SensorModel, AHitIsWorthLessWhenSpreadAndAPassThroughTakesEvidenceAway) {
  TestFrame f(64, 1000, 0);
  const SonarScan scan = f.scan();
  ModellerParams p;
  const SensorModel m(p, scan, 1e-2);
  for (double r : {2.0, 20.0, 90.0}) {
    const double one = m.hit_evidence(r, 1.0), spread = m.hit_evidence(r, 50.0);
    EXPECT_GE(one, 0.0);
    EXPECT_LE(one, 1.0);
    EXPECT_LT(spread, one) << r;
    EXPECT_LT(m.miss_evidence(r), 0.0) << r;
    // log((1 - P_d) / (1 - P_fa)) by hand.
    EXPECT_NEAR(m.miss_evidence(r), std::log(0.5 / (1.0 - m.false_alarm(r, 1.0))), 1e-12);
  }
  // Far out a cell spans fewer beams: fewer chances of a false alarm.
  EXPECT_LT(m.false_alarm(90.0, 1.0), m.false_alarm(2.0, 1.0));
}

// Echoes from one point, frame after frame, confirm its cell; once the point is gone the
// beams see through the cell and take it away again.
TEST(EvidenceGrid, RepeatedEchoesConfirmACellAndPassThroughsReleaseIt) {
  ModellerParams p;
  EvidenceGrid grid(p);
  const auto never_known = [](const Point&) { return false; };
  TestFrame blank(64, 600, 0);
  const SonarScan scan = blank.scan();
  const Pose pose{0, 0, 0};
  const Point target(30.0, 0.0);
  const std::int64_t k = cell_key(target.x(), target.y(), p.cell_m);
  Detections echo;
  echo.points = {target};
  echo.beams = {32};
  echo.ranges_m = {30.0};
  echo.false_alarm_bin = 1e-4;
  int confirmed_at = 0;
  for (int frame = 1; frame <= 6 && !confirmed_at; ++frame) {
    FrameView view(p, scan, pose);
    bool changed = false;
    const auto hit = grid.update(echo, view, 0.1 * frame, never_known, changed);
    ASSERT_EQ(hit, std::vector<std::int64_t>{k});
    if (grid.find(k)->confirmed) {
      EXPECT_TRUE(changed);
      confirmed_at = frame;
    }
  }
  // Each clean hit adds at most 1 of log-odds: 2.5 takes three frames.
  EXPECT_EQ(confirmed_at, 3);
  EXPECT_EQ(grid.dirty, std::vector<std::int64_t>{k});
  Detections none;
  none.false_alarm_bin = 1e-4;
  bool released = false;
  for (int frame = 0; frame < 40 && !released; ++frame) {
    FrameView view(p, scan, pose);
    bool changed = false;
    grid.update(none, view, 1.0 + 0.1 * frame, never_known, changed);
    released = grid.find(k) == nullptr;
    EXPECT_EQ(changed, released);
  }
  EXPECT_TRUE(released);
}

TEST(EvidenceGrid, AnEchoAtAKnownObstacleShadowsItsBeamAndAddsNoCell) {
  ModellerParams p;
  EvidenceGrid grid(p);
  TestFrame blank(64, 600, 0);
  const SonarScan scan = blank.scan();
  Detections echo;
  echo.points = {Point(30.0, 0.0)};
  echo.beams = {32};
  echo.ranges_m = {30.0};
  echo.false_alarm_bin = 1e-4;
  FrameView view(p, scan, Pose{});
  bool changed = false;
  grid.update(
      echo, view, 0.0, [](const Point&) { return true; }, changed);
  EXPECT_TRUE(grid.cells.empty());
  EXPECT_DOUBLE_EQ(view.shadow[32], 30.0);
  EXPECT_FALSE(view.seen_through(Point(40.0, 0.0), 60.0));  // behind it
  EXPECT_TRUE(view.seen_through(Point(20.0, 0.0), 60.0));   // before it
  EXPECT_FALSE(view.seen_through(Point(20.0, 0.0), 10.0));  // beyond the far limit
}

TEST(Outline, ARingOfCellsIsOnePieceWithItsHole) {
  // A 7 x 7 square of cells, one cell thick: the hole (5 x 5) is wider than the closing.
  std::vector<std::array<int, 2>> xy;
  for (int i = 0; i < 7; ++i) {
    xy.push_back({i, 0});
    xy.push_back({i, 6});
    if (i > 0 && i < 6) {
      xy.push_back({0, i});
      xy.push_back({6, i});
    }
  }
  const auto pieces = outline_pieces(cells(xy), 0.5, 2);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(geometry::validity_problem(pieces[0]), "");
  ASSERT_EQ(pieces[0].inners().size(), 1u);
  EXPECT_NEAR(bg::area(pieces[0]), 24 * 0.25, 1e-9);
  EXPECT_NEAR(std::abs(bg::area(pieces[0].inners()[0])), 25 * 0.25, 1e-9);
}

TEST(Outline, DiagonalStepsStayOnePieceAndFarCellsAnotherLargestFirst) {
  // A slanted wall of cells touching only at corners, and a 2 x 2 block far from it.
  std::vector<std::array<int, 2>> xy;
  for (int i = 0; i < 10; ++i) xy.push_back({i, i});
  for (int x = 40; x < 42; ++x)
    for (int y = 0; y < 2; ++y) xy.push_back({x, y});
  const auto pieces = outline_pieces(cells(xy), 1.0, 1);
  ASSERT_EQ(pieces.size(), 2u);
  for (const auto& piece : pieces) EXPECT_EQ(geometry::validity_problem(piece), "");
  EXPECT_GT(bg::area(pieces[0]), bg::area(pieces[1]));
  EXPECT_NEAR(bg::area(pieces[1]), 4.0, 1e-9);
  // Every cell of the wall lies in the first piece.
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(bg::within(Point(i + 0.5, i + 0.5), pieces[0])) << i;
}

TEST(KnownArea, FootprintsAddUpByTileOnlyAfterTheVehicleMovedOrTurned) {
  TestFrame f(64, 990, 0);  // 1 to 100 m
  const SonarScan scan = f.scan();
  KnownArea known({1.0, 1.0, 3.0});
  ASSERT_TRUE(known.add(scan, Pose{0, 0, 0}));
  const double sector = (100.0 * 100.0 - 1.0) * scan.fov_rad / 2.0;
  double area = 0;
  for (const auto& piece : known.pieces()) area += bg::area(piece);
  EXPECT_NEAR(area, sector, 0.02 * sector);
  // Pieces are cut to 128 m tiles: the footprint from (0, 0) reaches two tiles in y.
  EXPECT_GE(known.pieces().size(), 2u);
  for (const auto& piece : known.pieces()) {
    geometry::Box b;
    bg::envelope(piece, b);
    EXPECT_EQ(std::floor(b.min_corner().y() / KnownArea::kTile_m),
              std::floor((b.max_corner().y() - 1e-6) / KnownArea::kTile_m));
  }
  EXPECT_FALSE(known.add(scan, Pose{0.5, 0, 0.02}));  // 0.5 m and 1.1 deg: not yet
  EXPECT_TRUE(known.add(scan, Pose{0, 0, 0.1}));      // 5.7 deg
  EXPECT_TRUE(known.add(scan, Pose{50, 0, 0.1}));
  double more = 0;
  for (const auto& piece : known.pieces()) more += bg::area(piece);
  EXPECT_GT(more, area + 0.3 * sector);
}

// The modeller's hand-off: whatever its parts made, a shape Boost.Geometry calls invalid
// leaves as its convex hull, counted. A bow tie given as a known obstacle goes through the
// same hand-off as a traced outline and a union.
TEST(Modeller, AShapeTheGeometryCallsInvalidLeavesAsItsHullAndIsCounted) {
  const auto bow_tie = geometry::polygon_from_points({{0, 0}, {10, 10}, {10, 0}, {0, 10}, {0, 0}});
  ASSERT_NE(geometry::validity_problem(bow_tie), "");
  const auto square =
      geometry::polygon_from_points({{40, 0}, {50, 0}, {50, 10}, {40, 10}, {40, 0}});
  ModellerParams p;
  Modeller m(p, {bow_tie, square});
  EXPECT_EQ(m.repaired_shapes(), 1u);
  ASSERT_EQ(m.map().obstacles.size(), 2u);
  for (const auto& o : m.map().obstacles) EXPECT_EQ(geometry::validity_problem(o.shape), "");
  for (const auto& c : m.map().c_obstacles) EXPECT_EQ(geometry::validity_problem(c.shape), "");
  for (const auto& v : bow_tie.outer()) EXPECT_TRUE(bg::covered_by(v, m.map().obstacles[0].shape));
  EXPECT_NEAR(bg::area(m.map().obstacles[0].shape), 100.0, 1e-9);  // the hull: the square 0..10
  EXPECT_NEAR(bg::area(m.map().obstacles[1].shape), 100.0, 1e-9);  // unchanged
}

}  // namespace
}  // namespace taut::mapping

// Growth by d_c, union (Fig. 2), simplification, and scenario loading with its errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>

#include "common/config/config.hpp"
#include "common/geometry/geometry.hpp"
#include "common/scenario/scenario.hpp"
#include "tests/support/clearance_oracle.hpp"
#include "tests/support/hostile_maps.hpp"
#include "tests/support/scenario_text.hpp"

namespace taut {
namespace {
namespace bg = boost::geometry;
using geometry::MultiPolygon;
using geometry::Point;
using geometry::Polygon;

Polygon square(double x0, double y0, double side) {
  return geometry::make_polygon(
      {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}});
}

TEST(Geometry, ClockwiseInputIsCorrectedNotEmptied) {
  // Listed clockwise in (x, y): Boost's buffer would silently return nothing.
  const Polygon p = geometry::make_polygon({{0, 0}, {0, 10}, {10, 10}, {10, 0}});
  EXPECT_NEAR(bg::area(p), 100.0, 1e-9);
  EXPECT_EQ(geometry::validity_problem(p), "");
  const MultiPolygon g = geometry::grow(p, 2.0);
  EXPECT_GT(bg::area(g), 100.0);
}

TEST(Geometry, GrowthContainsEveryPointWithinTheClearance) {
  const double d = 5.0;
  const Polygon p =
      geometry::make_polygon({{0, 0}, {30, 0}, {30, 4}, {4, 4}, {4, 20}, {0, 20}});  // an L
  for (int n : {8, 16, 32}) {
    geometry::GrowOptions o;
    o.points_per_circle = n;
    const MultiPolygon g = geometry::grow(p, d, o);
    ASSERT_EQ(geometry::validity_problem(g), "") << n;
    // Points at exactly d from the outline, all around: inside the grown region.
    for (const auto& q : geometry::sample_boundary(p, 0.5)) {
      for (double a = 0; a < 2 * std::numbers::pi; a += 0.05) {
        const Point r(q.x() + d * std::cos(a), q.y() + d * std::sin(a));
        if (bg::distance(r, p) < d - 1e-9) continue;  // nearer to another edge: inside anyway
        EXPECT_TRUE(bg::covered_by(r, g)) << "n " << n << " at " << r.x() << "," << r.y();
      }
    }
    // And not much more: the area is close to the exact Minkowski sum's.
    const double exact =
        bg::area(p) + static_cast<double>(bg::perimeter(p)) * d + std::numbers::pi * d * d;
    EXPECT_LT(bg::area(g), exact * 1.06) << n;
    EXPECT_GT(bg::area(g), exact * 0.97) << n;
  }
}

TEST(Geometry, SeparatedObstaclesBecomeOneCObstacleWhenTheirGrowthsOverlap) {
  // Fig. 2: two squares 6 m apart; grown by 2 m they stay apart, by 4 m they unite.
  const MultiPolygon two = geometry::unite({square(0, 0, 10), square(16, 0, 10)});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(geometry::grow(two, 2.0).size(), 2u);
  const MultiPolygon one = geometry::grow(two, 4.0);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(geometry::validity_problem(one), "");
  EXPECT_TRUE(bg::covered_by(Point(13, 5), one));  // the gap between them is closed
}

// Every boundary point of the growth within [d, d + corner tolerance] of the shape, sampled
// every 1 cm: convex, concave, holed, thin and nearly degenerate shapes.
void expect_exact_growth(const geometry::Polygon& shape, double d, int n, const std::string& what) {
  geometry::GrowOptions o;
  o.points_per_circle = n;
  const MultiPolygon g = geometry::grow(shape, d, o);
  ASSERT_EQ(geometry::validity_problem(g), "") << what;
  ASSERT_FALSE(g.empty()) << what;
  const double tol = geometry::corner_tolerance(d, n);
  double lo = 1e300, hi = 0;
  for (const auto& poly : g) {
    for (const auto& q : geometry::sample_boundary(poly, 0.01)) {
      const double dist = bg::distance(q, shape);
      lo = std::min(lo, dist);
      hi = std::max(hi, dist);
    }
  }
  EXPECT_GE(lo, d - 1e-9) << what << " " << std::setprecision(17) << lo;
  EXPECT_LE(hi, d + tol + 1e-9) << what;
}

TEST(Geometry, GrownBoundaryLiesBetweenDcAndTheCornerTolerance) {
  EXPECT_NEAR(geometry::corner_tolerance(9.0, 16), 9.0 * (1 / std::cos(std::numbers::pi / 16) - 1),
              1e-15);
  expect_exact_growth(square(0, 0, 10), 3.0, 16, "square");
  expect_exact_growth(geometry::make_polygon({{0, 0}, {30, 0}, {30, 4}, {4, 4}, {4, 20}, {0, 20}}),
                      5.0, 16, "L");
  expect_exact_growth(geometry::make_polygon({{0, 0}, {0.4, 0}, {0.4, 60}, {0, 60}}), 9.0, 16,
                      "thin wall");
  expect_exact_growth(geometry::make_polygon({{0, 0}, {40, 0}, {40, 40}, {0, 40}},
                                             {{{10, 10}, {30, 10}, {30, 30}, {10, 30}}}),
                      4.0, 32, "ring with a hole");
  expect_exact_growth(geometry::make_polygon(
                          {{0, 0}, {20, 0}, {20, 20}, {11, 20}, {11, 2}, {9, 2}, {9, 20}, {0, 20}}),
                      3.0, 16, "a slot narrower than 2 d");
  expect_exact_growth(geometry::make_polygon({{0, 0}, {10, 0}, {20, 1e-7}, {30, 0}, {30, 5}}), 2.0,
                      16, "nearly collinear");
}

// The oracle's view of a growth (tests/support/clearance_oracle.hpp, no Boost): every obstacle
// lies inside it and no point of its boundary comes nearer an obstacle than d - tolerance. The
// growth may be pieces that overlap: a boundary point inside another piece is not on the
// boundary of their union. Boundary points every d / 50 and at every vertex.
std::string oracle_cover_problem(const std::vector<oracle::Shape>& obstacles, double d,
                                 const MultiPolygon& grown) {
  std::vector<oracle::Shape> pieces;
  for (const auto& p : grown) {
    oracle::Shape s;
    auto ring = [](const geometry::Ring& r) {
      std::vector<oracle::Pt> out;
      for (std::size_t i = 0; i + 1 < r.size(); ++i) out.push_back({r[i].x(), r[i].y()});
      return out;
    };
    s.push_back(ring(p.outer()));
    for (const auto& h : p.inners()) s.push_back(ring(h));
    pieces.push_back(std::move(s));
  }
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    bool in = false;
    for (const auto& s : pieces) in = in || oracle::inside(obstacles[k][0][0], s);
    if (!in) return "obstacle " + std::to_string(k) + " is outside the growth";
  }
  const double need = d - geometry::growth_tolerance(d);
  for (std::size_t j = 0; j < pieces.size(); ++j) {
    for (const auto& r : pieces[j]) {
      for (std::size_t i = 0; i < r.size(); ++i) {
        const oracle::Pt a = r[i], b = r[(i + 1) % r.size()];
        const int n = 1 + static_cast<int>(std::hypot(b[0] - a[0], b[1] - a[1]) / (d / 50));
        for (int t = 0; t < n; ++t) {
          const oracle::Pt q{a[0] + (b[0] - a[0]) * t / n, a[1] + (b[1] - a[1]) * t / n};
          bool covered = false;
          for (std::size_t o = 0; o < pieces.size() && !covered; ++o)
            covered = o != j && oracle::inside(q, pieces[o]);
          if (covered) continue;
          for (std::size_t k = 0; k < obstacles.size(); ++k) {
            const double at = oracle::point_shape(q, obstacles[k]);
            if (at < need)
              return "a boundary point " + std::to_string(at) + " m from obstacle " +
                     std::to_string(k) + " (d " + std::to_string(d) + ")";
          }
        }
      }
    }
  }
  return "";
}

TEST(Geometry, AFrameOfWallsSharingTheirEndsKeepsEveryWallGrown) {
  // hm069's frame (../shared/repro): four walls whose ends share edges exactly. Boost's overlay
  // dropped the frame's C-obstacle and the planner flew through it.
  const std::vector<oracle::Shape> walls{{{{-1845.873, -737.348},
                                           {-1836.664, -739.845},
                                           {-1874.927, -673.106},
                                           {-1877.424, -682.315}}},
                                         {{{-1877.424, -682.315},
                                           {-1874.927, -673.106},
                                           {-1941.666, -711.369},
                                           {-1932.457, -713.866}}},
                                         {{{-1932.457, -713.866},
                                           {-1941.666, -711.369},
                                           {-1903.403, -778.108},
                                           {-1900.906, -768.899}}},
                                         {{{-1845.873, -737.348},
                                           {-1836.664, -739.845},
                                           {-1903.403, -778.108},
                                           {-1900.906, -768.899}}}};
  MultiPolygon shapes;
  for (const auto& w : walls) shapes.push_back(geometry::make_polygon({w[0].begin(), w[0].end()}));
  for (double d : {6.59, 2.0, 20.0}) {
    const MultiPolygon g = geometry::grow(shapes, d);
    EXPECT_EQ(oracle_cover_problem(walls, d, g), "") << d;
    for (const auto& s : shapes) EXPECT_EQ(geometry::cover_problem(s, d, g), "") << d;
  }
}

TEST(Geometry, GrowthHoldsTheClearanceOnThousandsOfHostileMaps) {
  // The oracle on every growth of tests/support/hostile_maps.hpp: touching, overlapping,
  // comb-shaped, framed and star-shaped obstacles, d 1-50 m, anywhere within +-1e5 m.
  test::HostileMapMaker maker(77);
  int failed = 0;
  for (int i = 0; i < 1000; ++i) {
    const test::HostileMap m = maker.make();
    MultiPolygon shapes;
    for (const auto& o : m.obstacles)
      shapes.push_back(geometry::make_polygon({o[0].begin(), o[0].end()}));
    const std::string why = oracle_cover_problem(m.obstacles, m.d_c, geometry::grow(shapes, m.d_c));
    if (!why.empty() && ++failed <= 5) ADD_FAILURE() << "map " << i << ": " << why;
  }
  EXPECT_EQ(failed, 0);
}

// Doors between corners (issue 32): tip to tip, tip to face and face to face, 1.001 and 0.999
// x 2 d wide, the whole turned by several angles and one tip turned about itself. A door the
// true growth leaves open stays open; a narrower one is closed.
TEST(Geometry, DoorsBetweenTipsAndFacesStayOpenAtOnePerMilleOverTwoDc) {
  const double d = 10.0;
  auto turned = [](std::vector<std::array<double, 2>> pts, double a, double cx, double cy) {
    for (auto& p : pts) {
      const double x = p[0] - cx, y = p[1] - cy;
      p = {cx + std::cos(a) * x - std::sin(a) * y, cy + std::sin(a) * x + std::cos(a) * y};
    }
    return pts;
  };
  // A diamond with its tip at (x, 0) pointing toward +x (dir 1) or -x (dir -1).
  auto diamond = [](double x, int dir) {
    const double c = x - dir * 20.0;
    return std::vector<std::array<double, 2>>{{c - 20, 0}, {c, -8}, {c + 20, 0}, {c, 8}};
  };
  auto face = [](double x, int dir) {  // a block whose face is the line x, on the side dir
    const double far = x + dir * 10.0;
    return std::vector<std::array<double, 2>>{{x, -60}, {far, -60}, {far, 60}, {x, 60}};
  };
  const double deg = std::numbers::pi / 180.0;
  int cases = 0;
  for (const char* kind : {"tip-tip", "tip-face", "face-face"}) {
    for (double theta : {0.0, 17.0, 45.0, 73.0, 130.0}) {
      for (double phi : {0.0, 11.0}) {  // the second tip turned about itself
        for (double f : {1.001, 0.999}) {
          const double w = f * 2 * d;
          std::vector<std::array<double, 2>> a, b;
          const std::string k = kind;
          a = k == "face-face" ? face(-w / 2, -1) : diamond(-w / 2, 1);
          b = k == "tip-tip" ? turned(diamond(w / 2, -1), phi * deg, w / 2, 0) : face(w / 2, 1);
          MultiPolygon shapes{geometry::make_polygon(turned(a, theta * deg, 0, 0)),
                              geometry::make_polygon(turned(b, theta * deg, 0, 0))};
          const MultiPolygon g = geometry::grow(shapes, d);
          const std::string what = k + " theta " + std::to_string(theta) + " phi " +
                                   std::to_string(phi) + " x " + std::to_string(f);
          if (f > 1) {
            ASSERT_EQ(g.size(), 2u) << what;
            EXPECT_FALSE(bg::intersects(g[0], g[1])) << what;
          } else {
            EXPECT_EQ(g.size(), 1u) << what;
          }
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 60);
  // Only the corners across the door are fine: the far tips keep 16 points per circle.
  const MultiPolygon two{geometry::make_polygon(diamond(-10.01, 1)),
                         geometry::make_polygon(diamond(10.01, -1))};
  const auto fine = geometry::door_corners(two[0], d, MultiPolygon{two[1]}, 16);
  EXPECT_EQ(std::count(fine.begin(), fine.end(), true), 1);
}

TEST(Geometry, FlatSidesAreExactSoADoorWiderThanTwoDcStaysOpen) {
  // Two walls end to end with a door between their end faces.
  const double d = 9.0;
  for (double f : {1.001, 0.999}) {
    const double w = f * 2 * d;
    const MultiPolygon walls =
        geometry::unite({geometry::make_polygon({{0, -100}, {1, -100}, {1, -w / 2}, {0, -w / 2}}),
                         geometry::make_polygon({{0, w / 2}, {1, w / 2}, {1, 100}, {0, 100}})});
    const MultiPolygon g = geometry::grow(walls, d);
    EXPECT_EQ(g.size(), f > 1 ? 2u : 1u) << f;
    // The door's middle, on the line through it: free by (w - 2 d) / 2 when open.
    EXPECT_EQ(bg::covered_by(Point(0.5, 0), g), f < 1) << f;
    EXPECT_EQ(bg::covered_by(Point(0.5, w / 2 - d - 1e-9), g), f < 1) << f;
  }
}

const char* kScenario = R"(name: t
description: "test"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [100, 0]
obstacles:
  - name: A
    points_m: [[40, -10], [40, 10], [60, 10], [60, -10]]
    known: false
  - name: B
    points_m: [[70, 20], [80, 20], [80, 30], [70, 30]]
    known: true
)";

using test::replace;
std::string error_of(const std::string& text) { return test::scenario_error(text, "s.yaml"); }

TEST(Scenario, LoadsAndCorrectsOrientationWithANote) {
  const auto s = scenario::load_scenario_text(kScenario, "s.yaml");
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_TRUE(s.obstacles[1].known);
  EXPECT_NEAR(bg::area(s.obstacles[0].shape), 400.0, 1e-9);
  ASSERT_EQ(s.notes.size(), 1u);  // A is listed clockwise in (north, east)
  EXPECT_EQ(s.notes[0],
            "s.yaml:8: obstacles[0].points_m: note: obstacle 'A' is listed clockwise "
            "in (north, east); its vertex order was reversed");
}

TEST(Scenario, BadGeometryIsRefusedWithFileLineAndName) {
  EXPECT_EQ(error_of(replace(kScenario, "[[40, -10], [40, 10], [60, 10], [60, -10]]",
                             "[[40, -10], [60, 10], [40, 10], [60, -10]]")),
            "s.yaml:8: obstacles[0].points_m: obstacle 'A' crosses itself: edges 0 and 2 meet at "
            "(50, 0)");
  EXPECT_EQ(error_of(replace(kScenario, "[[70, 20], [80, 20], [80, 30], [70, 30]]",
                             "[[70, 20], [80, 20], [90, 20]]")),
            "s.yaml:11: obstacles[1].points_m: obstacle 'B' is degenerate (zero area)");
  EXPECT_EQ(error_of(replace(kScenario, "start_m: [0, 0]", "start_m: [50, 0]")),
            "s.yaml:3: start_m: the start lies inside obstacle 'A'");
  EXPECT_EQ(error_of(replace(kScenario, "goal_m: [100, 0]", "goal_m: [75, 25]")),
            "s.yaml:5: goal_m: the goal lies inside obstacle 'B'");
  EXPECT_EQ(error_of(replace(kScenario, "name: B", "name: A")),
            "s.yaml:10: obstacles[1].name: duplicate obstacle name 'A'");
  EXPECT_EQ(error_of(replace(kScenario, "[70, 30]]", "[70]]")),
            "s.yaml:11: obstacles[1].points_m[3]: expected an [a, b] pair, got a list");
}

TEST(Scenario, EveryShippedScenarioLoads) {
  for (const char* name : {"fig6a", "fig6b", "fig4_tie", "fig5_wall", "basin", "concave"}) {
    const auto s = scenario::load_scenario(std::string(TAUT_SOURCE_DIR) + "/deploy/scenarios/" +
                                           name + ".yaml");
    EXPECT_FALSE(s.obstacles.empty()) << name;
    EXPECT_EQ(s.name, name);
  }
}

// A mission file where a scenario is expected: the first line says what it is.
TEST(Scenario, AMissionFileGetsAHint) {
  const std::string path = std::string(TAUT_SOURCE_DIR) + "/deploy/missions/fig6a.yaml";
  try {
    scenario::load_scenario(path);
    FAIL() << "a mission file loaded as a scenario";
  } catch (const config::ConfigError& e) {
    ASSERT_FALSE(e.problems().empty());
    EXPECT_EQ(e.problems().front(),
              path +
                  ": this looks like a mission file (its 'scenario' key names the "
                  "scenario); give that scenario file here, or fly the mission with "
                  "taut run or taut sim");
    EXPECT_GT(e.problems().size(), 1u) << "the key-by-key problems follow";
  }
}

}  // namespace
}  // namespace taut

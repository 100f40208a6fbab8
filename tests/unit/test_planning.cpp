// The VRBVG planner: eq. (6), the paper's figures, ties and hysteresis, edge cases, A* against
// a brute-force Dijkstra over the full visibility graph, and random-polygon fuzzing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "common/geometry/geometry.hpp"
#include "common/planning/planner.hpp"
#include "common/scenario/scenario.hpp"
#include "common/vehicle/velocity_triangle.hpp"
#include "tests/support/clearance_oracle.hpp"
#include "tests/support/naive_dijkstra.hpp"

namespace taut::planning {
namespace {
namespace bg = boost::geometry;
using geometry::MultiPolygon;
using geometry::Point;
constexpr double kPi = std::numbers::pi;

MultiPolygon grown(const scenario::Scenario& s, double d_c) {
  return geometry::grow(s.obstacle_union(), d_c);
}

scenario::Scenario load(const char* name) {
  return scenario::load_scenario(std::string(TAUT_SOURCE_DIR) + "/deploy/scenarios/" + name +
                                 ".yaml");
}

// No part of the path lies strictly inside CB (sampled every 5 cm, independent of enters()).
void expect_clear(const Plan& p, const MultiPolygon& cb, const std::string& what) {
  for (const auto& s : p.segments) {
    const int n = std::max(2, static_cast<int>(s.length_m / 0.05));
    for (int k = 1; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Point q(s.start.x() + t * (s.end.x() - s.start.x()),
                    s.start.y() + t * (s.end.y() - s.start.y()));
      bool inside = false;
      for (const auto& poly : cb) {
        if (!bg::within(q, poly)) continue;
        const geometry::Linestring ring(poly.outer().begin(), poly.outer().end());
        inside = inside || bg::distance(q, ring) > 1e-6;  // a hair inside an edge is on it
      }
      ASSERT_FALSE(inside) << what << ": path enters CB at " << q.x() << "," << q.y();
    }
  }
}

TEST(Eq6, ClosedForms) {
  const double cu = 1.5, cv = 0.5;
  EXPECT_DOUBLE_EQ(vehicle::speed_made_good(cu, cv, 0.0), cu + cv);
  EXPECT_NEAR(vehicle::speed_made_good(cu, cv, kPi), cu - cv, 1e-12);
  EXPECT_NEAR(vehicle::speed_made_good(cu, cv, kPi / 2), std::sqrt(cu * cu - cv * cv), 1e-12);
}

TEST(Planner, FreeWaterIsTheStraightLine) {
  Planner planner;
  Problem pr;
  pr.start = {0, 0};
  pr.goal = {300, 400};
  pr.c_v_mps = 0.5;
  pr.psi_c_rad = kPi;  // flowing south
  const Plan p = planner.plan(pr);
  ASSERT_EQ(p.status, Status::kOk);
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_NEAR(p.length_m, 500.0, 1e-9);
  const double alpha = kPi - std::atan2(400.0, 300.0);
  EXPECT_NEAR(p.cost_s, 500.0 / vehicle::speed_made_good(1.5, 0.5, alpha), 1e-9);
  EXPECT_NEAR(p.first_heading_rad, std::atan2(400.0, 300.0), 1e-12);
  EXPECT_EQ(p.unknown_m, p.length_m);  // no known area: all of it is unknown
}

// The time a flight is judged by ends at the goal disc: along the last straight segment, at
// the share of its length outside the disc (constant ground speed on a straight line).
TEST(Planner, TimeToTheGoalDiscEndsWhereThePathEntersIt) {
  Planner planner;
  Problem pr;
  pr.start = {0, 0};
  pr.goal = {300, 400};
  pr.c_v_mps = 0.5;
  pr.psi_c_rad = kPi;
  const Plan p = planner.plan(pr);
  ASSERT_EQ(p.segments.size(), 1u);
  EXPECT_NEAR(time_to_disc(p, pr.goal, 5.0), p.cost_s * 495.0 / 500.0, 1e-9);
  EXPECT_NEAR(time_to_disc(p, pr.goal, 0.0), p.cost_s, 1e-9);
  EXPECT_EQ(time_to_disc(p, pr.goal, 600.0), 0.0);  // starts inside
  // Around an obstacle: the disc is entered on the last segment, after the others in full.
  pr.cb = MultiPolygon{{{{140, 180}, {160, 180}, {160, 220}, {140, 220}, {140, 180}}}};
  bg::correct(pr.cb);
  const Plan around = planner.plan(pr);
  ASSERT_GE(around.segments.size(), 2u);
  const auto& last = around.segments.back();
  const double before = around.cost_s - last.travel_time_s;
  EXPECT_NEAR(time_to_disc(around, pr.goal, 5.0),
              before + last.travel_time_s * (1 - 5.0 / last.length_m), 1e-9);
}

// Dijkstra over a built graph's links, with eq. (6) as the cost: the graph's optimum.
double graph_optimum(const Graph& g, const Problem& pr) {
  std::vector<double> d(g.nodes.size(), std::numeric_limits<double>::infinity());
  std::vector<bool> done(g.nodes.size(), false);
  d[0] = 0;
  for (std::size_t round = 0; round < g.nodes.size(); ++round) {
    std::size_t u = g.nodes.size();
    for (std::size_t i = 0; i < g.nodes.size(); ++i) {
      if (!done[i] && (u == g.nodes.size() || d[i] < d[u])) u = i;
    }
    if (u == g.nodes.size() || !std::isfinite(d[u])) break;
    done[u] = true;
    for (const auto& [a, b] : g.links) {
      if (a != u && b != u) continue;
      const std::size_t v = a == u ? b : a;
      const Point &p = g.nodes[u], &q = g.nodes[v];
      const double theta = std::atan2(q.y() - p.y(), q.x() - p.x());
      d[v] = std::min(d[v], d[u] + vehicle::travel_time(bg::distance(p, q), pr.c_u_mps, pr.c_v_mps,
                                                        pr.psi_c_rad - theta));
    }
  }
  return d[1];
}

// Every consecutive pair of `band` (points of the graph) is a link.
void expect_band(const Graph& g, const std::vector<Point>& band, const std::string& what) {
  for (std::size_t i = 0; i + 1 < band.size(); ++i) {
    const std::size_t a = g.node_at(band[i]), b = g.node_at(band[i + 1]);
    ASSERT_LT(a, g.nodes.size()) << what << ": no node at " << bg::wkt(band[i]);
    ASSERT_LT(b, g.nodes.size()) << what << ": no node at " << bg::wkt(band[i + 1]);
    EXPECT_TRUE(g.linked(a, b)) << what << ": " << bg::wkt(band[i]) << " - " << bg::wkt(band[i + 1])
                                << " is not a link";
  }
}

// Fig. 3: a RB visibility graph in C-space with two obstacles. The figure's coordinates are not
// in the text; this reconstruction keeps what it describes. X lies across the line q_init-q_goal
// (so q_init-q_goal is no link) with Y below it and a gap between them. The graph holds the band
// over X (q_init A1 B1 q_goal), the band through the gap (q_init A3 B3 q_goal), the band under
// Y with its CB edge (q_init A2 B2 q_goal here, Y being a rectangle), and the edges of CB
// between adjoining nodes that a band runs along; segments into CB, and segments that are not
// tangent at a corner (a band would not stay there), are not links. A* over the lazily built
// graph finds the optimum of the full one.
TEST(Graph, Fig3TwoObstaclesHoldTheBandConfigurations) {
  Problem pr;
  pr.start = {0, 30};
  pr.goal = {200, -20};
  pr.cb = {geometry::make_polygon({{60, 10}, {120, 10}, {120, 50}, {60, 50}}),     // X
           geometry::make_polygon({{70, -60}, {130, -60}, {130, -5}, {70, -5}})};  // Y
  const Graph g = rb_visibility_graph(pr);
  ASSERT_EQ(g.nodes.size(), 2u + 8u);  // q_init, q_goal and the eight convex corners
  EXPECT_FALSE(g.linked(0, 1));        // q_init-q_goal crosses X
  const Point a1(60, 50), b1(120, 50), a3(60, 10), b3(130, -5), a2(70, -60), b2(130, -60);
  expect_band(g, {pr.start, a1, b1, pr.goal}, "over X");
  expect_band(g, {pr.start, a3, b3, pr.goal}, "through the gap");
  expect_band(g, {pr.start, a2, b2, pr.goal}, "under Y");
  // Not links: into CB (q_init to X's far corner), X's diagonal, and a segment in free water
  // that is not tangent at one end (Y's top-left corner up to X's bottom-left one: Y's two
  // edges lie on either side of it, so no taut band leaves Y's corner that way).
  EXPECT_FALSE(g.linked(0, g.node_at({120, 10})));
  EXPECT_FALSE(g.linked(g.node_at(a1), g.node_at({120, 10})));
  EXPECT_FALSE(g.linked(g.node_at({70, -5}), g.node_at(a3)));
  EXPECT_FALSE(enters(pr.cb, {70, -5}, a3));  // free water all the same
  const Search s = astar(pr);
  ASSERT_TRUE(std::isfinite(s.cost_s));
  EXPECT_NEAR(s.cost_s, graph_optimum(g, pr), 1e-9 * s.cost_s);
  pr.c_v_mps = 0.5;  // and under a current
  pr.psi_c_rad = kPi / 3;
  EXPECT_NEAR(astar(pr).cost_s, graph_optimum(rb_visibility_graph(pr), pr),
              1e-9 * astar(pr).cost_s);
}

// Two obstacles whose C-obstacles join (Fig. 2) make one region with a pocket: the concave
// corners where they join are no nodes, the CB edges into them are no links (no taut band
// touches a pocket), and the band bridges the pocket with a tangent link instead.
TEST(Graph, JoinedCObstaclesAreBridgedNotFollowedIntoThePocket) {
  Problem pr;
  pr.start = {0, 0};
  pr.goal = {100, 0};
  pr.cb = geometry::unite({geometry::make_polygon({{30, -10}, {50, -10}, {50, 30}, {30, 30}}),
                           geometry::make_polygon({{45, -35}, {70, -35}, {70, 5}, {45, 5}})});
  ASSERT_EQ(pr.cb.size(), 1u);
  const Graph g = rb_visibility_graph(pr);
  EXPECT_EQ(g.node_at({50, 5}), g.nodes.size());    // concave: no node
  EXPECT_EQ(g.node_at({45, -10}), g.nodes.size());  // concave: no node
  ASSERT_EQ(g.nodes.size(), 2u + 6u);
  EXPECT_TRUE(g.linked(g.node_at({50, 30}), g.node_at({70, 5})));  // across the pocket's mouth
  expect_band(g, {pr.start, {30, 30}, {50, 30}, pr.goal}, "over the top");
  expect_band(g, {pr.start, {45, -35}, {70, -35}, pr.goal}, "under the bottom");
  EXPECT_NEAR(astar(pr).cost_s, graph_optimum(g, pr), 1e-9 * astar(pr).cost_s);
}

TEST(Planner, Fig4TieTakesTheRightHandPathAndKeepsItWithHysteresis) {
  const auto sc = load("fig4_tie");
  Problem pr;
  pr.start = sc.start;
  pr.goal = sc.goal;
  pr.cb = grown(sc, 5.0);
  pr.c_v_mps = 0.5144;  // 1 knot, head-on (psi_c = pi), as in section IV
  pr.psi_c_rad = kPi;
  Planner planner;
  const Plan p = planner.plan(pr);
  ASSERT_EQ(p.status, Status::kOk);
  EXPECT_EQ(p.side, Side::kRight);
  for (const auto& s : p.segments) EXPECT_GE(s.end.y(), -1e-9) << "a vertex on the left";
  expect_clear(p, pr.cb, "fig4");
  // The two sides cost the same: the mirrored search agrees to 1e-9.
  const Search left = astar(pr, Side::kLeft), right = astar(pr, Side::kRight);
  EXPECT_NEAR(left.cost_s, right.cost_s, 1e-9 * right.cost_s);
  // Start 1 m to the left: the left path is now slightly cheaper, but within the 5 %
  // hysteresis the planner stays right; 40 m to the left, it switches.
  pr.start = {0, -1};
  const Search l1 = astar(pr, Side::kLeft), r1 = astar(pr, Side::kRight);
  ASSERT_LT(l1.cost_s, r1.cost_s);
  ASSERT_LT(r1.cost_s, l1.cost_s * 1.05);
  EXPECT_EQ(planner.plan(pr).side, Side::kRight);
  Planner fresh;
  EXPECT_EQ(fresh.plan(pr).side, Side::kLeft);
  pr.start = {0, -40};
  EXPECT_EQ(planner.plan(pr).side, Side::kLeft);
}

// The hysteresis covers changes of the map, not only ties and the vehicle's motion: a block
// across the track whose modelled outline gains a 3 m bump on one side, then on the other,
// map after map (a wall's fragments merging and splitting). A fresh planner's best side
// flips with every map; the planner that remembers its side keeps it.
TEST(Planner, TheRouteDoesNotFlipWithAMapThatWavers) {
  const auto block = geometry::make_polygon({{90, -20}, {110, -20}, {110, 20}, {90, 20}});
  const auto bump = [](double sign) {
    return geometry::make_polygon(
        {{96, sign * 19}, {104, sign * 19}, {104, sign * 23}, {96, sign * 23}});
  };
  Planner kept;
  int fresh_flips = 0, kept_flips = 0;
  Side fresh_last = Side::kStraight, kept_last = Side::kStraight;
  for (int cycle = 0; cycle < 20; ++cycle) {
    geometry::MultiPolygon shape;
    bg::union_(block, bump(cycle % 2 == 0 ? 1.0 : -1.0), shape);
    Problem pr;
    pr.start = {0, 0};
    pr.goal = {200, 0};
    pr.cb = geometry::grow(shape.front(), 5.0);
    const Plan f = Planner().plan(pr), k = kept.plan(pr);
    ASSERT_EQ(k.status, Status::kOk);
    const Search other = astar(pr, f.side == Side::kRight ? Side::kLeft : Side::kRight);
    ASSERT_LT(other.cost_s, f.cost_s * 1.05) << "the two sides are within the hysteresis";
    fresh_flips += cycle > 0 && f.side != fresh_last;
    kept_flips += cycle > 0 && k.side != kept_last;
    fresh_last = f.side;
    kept_last = k.side;
  }
  std::printf(
      "[ measure ] wavering map, 20 cycles: a fresh planner changed side %d times, the "
      "planner %d\n",
      fresh_flips, kept_flips);
  EXPECT_GE(fresh_flips, 19);
  EXPECT_EQ(kept_flips, 0);
}

TEST(Planner, Fig6ArrangementsGiveDifferentPaths) {
  const auto a = load("fig6a"), b = load("fig6b");
  auto plan_of = [](const scenario::Scenario& s) {
    Problem pr;
    pr.start = s.start;
    pr.goal = s.goal;
    pr.cb = grown(s, 5.0);
    pr.c_v_mps = 0.5144;
    pr.psi_c_rad = kPi;
    Planner planner;
    const Plan p = planner.plan(pr);
    expect_clear(p, pr.cb, s.name);
    return p;
  };
  const Plan pa = plan_of(a), pb = plan_of(b);
  ASSERT_EQ(pa.status, Status::kOk);
  ASSERT_EQ(pb.status, Status::kOk);
  std::printf(
      "[ measure ] fig6a: %zu segments, %.1f m, %.1f s; fig6b: %zu segments, %.1f m, %.1f s\n",
      pa.segments.size(), pa.length_m, pa.cost_s, pb.segments.size(), pb.length_m, pb.cost_s);
  bool differ = pa.segments.size() != pb.segments.size();
  for (std::size_t i = 0; !differ && i < pa.segments.size(); ++i) {
    differ = bg::distance(pa.segments[i].end, pb.segments[i].end) > 1.0;
  }
  EXPECT_TRUE(differ);
}

TEST(Planner, PathsAroundCObstaclesGrownBeyondTwoRminAreFlyable) {
  // Remark 1: d_c > 2 R_min. At 1.5 m/s and 5 deg/s, R_min = 17.2 m: d_c = 40 m.
  const double r_min = 1.5 / (5.0 * kPi / 180.0);
  for (const char* name : {"fig6a", "fig6b", "fig4_tie", "basin"}) {
    const auto sc = load(name);
    Problem pr;
    pr.start = sc.start;
    pr.goal = sc.goal;
    pr.cb = grown(sc, 40.0);
    pr.c_v_mps = 0.5144;
    pr.psi_c_rad = kPi;
    Planner planner;
    const Plan p = planner.plan(pr);
    if (p.status != Status::kOk) continue;  // e.g. a basin closed off by 40 m of clearance
    std::printf("[ measure ] %-8s d_c 40 m: tightest corner fillet %.1f m (R_min %.1f m)\n", name,
                p.min_fillet_radius_m, r_min);
    EXPECT_GE(p.min_fillet_radius_m, r_min) << name;
    expect_clear(p, pr.cb, name);
  }
}

// Flying a path along CB's boundary, the vehicle is as often a hair inside as outside. A hair
// inside is on the boundary: the plan goes on along it (PATH_OK), where an escape would turn
// psi_d across the path for a cycle (seen in a Fig. 6(a) run as a one-cycle swing of psi_d to
// 124 deg at 4 mm inside a vertex). Deeper inside, the escape stays.
TEST(Planner, AHairInsideTheBoundaryIsOnItNotAnEscape) {
  Problem pr;
  pr.cb = geometry::grow(geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}}), 5.0);
  pr.start = {0, 0};
  pr.goal = {100, 0};
  Planner first;
  const Plan from_far = first.plan(pr);
  ASSERT_EQ(from_far.status, Status::kOk);
  ASSERT_GE(from_far.segments.size(), 3u);
  const Point vertex = from_far.segments[0].end;  // where the band first touches CB
  Problem on = pr;
  on.start = vertex;
  const Plan along = Planner().plan(on);
  ASSERT_EQ(along.status, Status::kOk) << along.reason;
  Problem in = pr;
  const double ux = 50 - vertex.x(), uy = 0 - vertex.y(), ul = std::hypot(ux, uy);
  in.start = Point(vertex.x() + 0.004 * ux / ul, vertex.y() + 0.004 * uy / ul);
  ASSERT_TRUE(bg::within(in.start, pr.cb));
  const Plan hair = Planner().plan(in);
  EXPECT_EQ(hair.status, Status::kOk) << hair.reason;
  EXPECT_NE(hair.reason.find("on the C-obstacle boundary"), std::string::npos) << hair.reason;
  EXPECT_LT(std::abs(std::remainder(hair.first_heading_rad - along.first_heading_rad, 2 * kPi)),
            0.05);
  expect_clear(hair, pr.cb, "a hair inside");
  // 0.4 m along the way in (0.32 m from the flat side), beyond the 0.25 m tolerance: the
  // escape stays.
  Problem deep = pr;
  deep.start = Point(vertex.x() + 0.4 * ux / ul, vertex.y() + 0.4 * uy / ul);
  EXPECT_EQ(Planner().plan(deep).status, Status::kEscaping);
  // psi_d is aimed from the vehicle, not from the boundary point: 0.2 m inside the middle of
  // an edge, the course points back out toward the path.
  const Segment& edge = along.segments[0];
  const Point mid((edge.start.x() + edge.end.x()) / 2, (edge.start.y() + edge.end.y()) / 2);
  const double ex = edge.end.x() - edge.start.x(), ey = edge.end.y() - edge.start.y(),
               el = std::hypot(ex, ey);
  double nx = -ey / el,
         ny = ex / el;  // the edge's normal into CB (the path may run either way round)
  if (!bg::within(Point(mid.x() + 0.2 * nx, mid.y() + 0.2 * ny), pr.cb)) nx = -nx, ny = -ny;
  Problem drifted = pr;
  drifted.start = Point(mid.x() + 0.2 * nx, mid.y() + 0.2 * ny);
  ASSERT_TRUE(bg::within(drifted.start, pr.cb));
  const Plan back = Planner().plan(drifted);
  ASSERT_EQ(back.status, Status::kOk) << back.reason;
  const double hx = std::cos(back.first_heading_rad), hy = std::sin(back.first_heading_rad);
  EXPECT_LT(hx * nx + hy * ny, -1e-3) << "not steered back out";
  EXPECT_GT((hx * ex + hy * ey) / el, std::cos(kPi / 4)) << "steered across the path";
  // Without the tolerance, the old behaviour: an escape, across the path.
  PlannerParams strict;
  strict.boundary_tolerance_m = 0;
  const Plan escape = Planner(strict).plan(in);
  EXPECT_EQ(escape.status, Status::kEscaping);
  EXPECT_GT(std::abs(std::remainder(escape.first_heading_rad - along.first_heading_rad, 2 * kPi)),
            0.5);
}

// The way out of CB never crosses what CB was grown from. A thin wall's C-obstacle merged
// with a block's to its north: from 3 m north of the wall the nearest free water is 13.2 m
// south, across the wall (the escape went there before; walls seed 2 flew it into the wall).
// The way out goes along the gap between them instead.
TEST(Planner, AnEscapeNeverCrossesTheObstacleCBWasGrownFrom) {
  const double dc = 10.0;
  const auto wall = geometry::make_polygon({{0, -0.2}, {100, -0.2}, {100, 0.2}, {0, 0.2}});
  const auto block = geometry::make_polygon({{0, 12}, {100, 12}, {100, 30}, {0, 30}});
  geometry::MultiPolygon cb;
  bg::union_(geometry::grow(wall, dc), geometry::grow(block, dc), cb);
  ASSERT_EQ(cb.size(), 1u);
  Problem pr;
  pr.cb = cb;
  pr.start = {50, 3};
  pr.goal = {50, -60};
  // Without the obstacles the way out is the nearest: across the wall.
  const Plan blind = Planner().plan(pr);
  ASSERT_EQ(blind.status, Status::kEscaping) << blind.reason;
  EXPECT_LT(blind.segments.front().end.y(), -10.0);
  EXPECT_TRUE(bg::intersects(geometry::Segment(pr.start, blind.segments.front().end), wall));
  pr.obstacles = {wall, block};
  const Plan p = Planner().plan(pr);
  ASSERT_EQ(p.status, Status::kEscaping) << p.reason;
  const Segment& leg = p.segments.front();
  std::printf("[ measure ] escape from (50, 3): leg to (%.1f, %.1f)\n", leg.end.x(), leg.end.y());
  EXPECT_FALSE(bg::intersects(geometry::Segment(leg.start, leg.end), wall));
  EXPECT_FALSE(bg::intersects(geometry::Segment(leg.start, leg.end), block));
  EXPECT_FALSE(bg::within(leg.end, cb));
  Plan after = p;
  after.segments.erase(after.segments.begin());
  expect_clear(after, cb, "after the way out");
}

// A node closer than the capture radius counts as reached: psi_d aims past it, so the course
// does not swing while the vehicle passes over the node.
TEST(Planner, PsiDAimsPastANodeWithinTheCaptureRadius) {
  Problem pr;
  pr.cb = geometry::grow(geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}}), 5.0);
  pr.start = {0, 0};
  pr.goal = {100, 0};
  const Plan far = Planner().plan(pr);
  ASSERT_GE(far.segments.size(), 2u);
  const Point node = far.segments[0].end;
  const double dx = node.x() - pr.start.x(), dy = node.y() - pr.start.y(), l = std::hypot(dx, dy);
  pr.start = Point(node.x() - 0.05 * dx / l, node.y() - 0.05 * dy / l);  // 5 cm before the node
  const Plan near = Planner().plan(pr);
  ASSERT_EQ(near.status, Status::kOk) << near.reason;
  ASSERT_GE(near.segments.size(), 2u);
  ASSERT_LT(near.segments[0].length_m, 1.0);
  const Point next = near.segments[1].end;
  EXPECT_NEAR(near.first_heading_rad, std::atan2(next.y() - pr.start.y(), next.x() - pr.start.x()),
              1e-9);
  PlannerParams no_capture;
  no_capture.capture_radius_m = 0;
  const Plan raw = Planner(no_capture).plan(pr);
  const Point first = raw.segments[0].end;
  EXPECT_NEAR(raw.first_heading_rad, std::atan2(first.y() - pr.start.y(), first.x() - pr.start.x()),
              1e-9);
  // Far from every node the two agree.
  EXPECT_NEAR(far.first_heading_rad, std::atan2(dy, dx), 1e-9);
}

TEST(Planner, EdgeCasesHaveAStatusNotACrash) {
  const MultiPolygon cb =
      geometry::grow(geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}}), 5.0);
  Planner planner;
  Problem pr;
  pr.cb = cb;
  pr.start = {0, 0};
  pr.goal = {50, 0};  // inside
  Plan p = planner.plan(pr);
  EXPECT_EQ(p.status, Status::kNoPath);
  EXPECT_EQ(p.reason, "the goal lies inside a C-obstacle");
  pr.goal = {100, 0};
  pr.start = {36, 0};  // drifted into the clearance
  p = planner.plan(pr);
  ASSERT_EQ(p.status, Status::kEscaping);
  // 1 m to the flat side (grown by exactly 5 m), plus the 0.5 m margin.
  EXPECT_NEAR(p.segments.front().length_m, 1.5, 1e-9);
  EXPECT_NEAR(p.first_heading_rad, kPi, 1e-9);  // straight back out, south
  pr.start = {97, 0};
  EXPECT_EQ(planner.plan(pr).status, Status::kGoalReached);
  // Inside the notch where two grown obstacles overlap: the nearest boundary point is the
  // notch's reflex vertex, and the way out must not lead back into the other disc.
  Problem notch;
  notch.cb = geometry::grow(
      geometry::unite(
          {geometry::make_polygon({{-0.1, 3.9}, {0.1, 3.9}, {0.1, 4.1}, {-0.1, 4.1}}),
           geometry::make_polygon({{-0.1, -4.1}, {0.1, -4.1}, {0.1, -3.9}, {-0.1, -3.9}})}),
      5.0);
  notch.start = {2.86, 0.14};
  notch.goal = {50, 0};
  p = planner.plan(notch);
  ASSERT_EQ(p.status, Status::kEscaping) << p.reason;
  bool exit_inside = false;
  for (const auto& poly : notch.cb)
    exit_inside = exit_inside || bg::within(p.segments.front().end, poly);
  EXPECT_FALSE(exit_inside);
  // A goal enclosed by a ring of C-obstacle.
  const MultiPolygon ring =
      geometry::grow(geometry::make_polygon({{80, -30}, {140, -30}, {140, 30}, {80, 30}},
                                            {{{90, -20}, {90, 20}, {130, 20}, {130, -20}}}),
                     1.0);
  pr.cb = ring;
  pr.start = {0, 0};
  pr.goal = {110, 0};
  p = planner.plan(pr);
  EXPECT_EQ(p.status, Status::kNoPath);
  EXPECT_EQ(p.reason, "no path in the current model");
  // A current stronger than the vehicle, flowing away from the goal.
  Problem strong;
  strong.start = {0, 0};
  strong.goal = {100, 0};
  strong.c_v_mps = 2.0;
  strong.psi_c_rad = kPi;
  p = planner.plan(strong);
  EXPECT_EQ(p.status, Status::kNoPath);
  EXPECT_EQ(p.reason, "no path: the current is too strong");
  EXPECT_FALSE(std::isnan(p.cost_s));
  // Touching and collinear obstacles: two squares sharing an edge, one sharing a corner.
  Problem touch;
  touch.cb = geometry::unite({geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}}),
                              geometry::make_polygon({{40, 10}, {60, 10}, {60, 30}, {40, 30}}),
                              geometry::make_polygon({{60, 30}, {80, 30}, {80, 50}, {60, 50}})});
  touch.start = {0, 20};
  touch.goal = {120, 20};
  p = planner.plan(touch);
  ASSERT_EQ(p.status, Status::kOk);
  expect_clear(p, touch.cb, "touching");
}

// The least distance from the path to the true obstacles, sampled every 1 cm.
double path_clearance(const Plan& p, const MultiPolygon& truth) {
  double least = std::numeric_limits<double>::infinity();
  for (const auto& s : p.segments) {
    const int n = std::max(2, static_cast<int>(s.length_m / 0.01));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      least = std::min(least, static_cast<double>(
                                  bg::distance(Point(s.start.x() + t * (s.end.x() - s.start.x()),
                                                     s.start.y() + t * (s.end.y() - s.start.y())),
                                               truth)));
    }
  }
  return least;
}

TEST(Planner, ADoorWiderThanTwoDcIsPassedWithTheClearanceAndANarrowerOneIsNot) {
  // Two 100 m walls end to end across the way, a door between their end faces.
  const double d = 9.0;
  for (double f : {1.001, 0.999}) {
    const double w = f * 2 * d;
    const MultiPolygon walls =
        geometry::unite({geometry::make_polygon({{0, -100}, {1, -100}, {1, -w / 2}, {0, -w / 2}}),
                         geometry::make_polygon({{0, w / 2}, {1, w / 2}, {1, 100}, {0, 100}})});
    Problem pr;
    pr.cb = geometry::grow(walls, d);
    pr.start = {-50, 3};
    pr.goal = {50, -2};
    const Plan p = Planner().plan(pr);
    ASSERT_EQ(p.status, Status::kOk) << f << ": " << p.reason;
    EXPECT_GE(path_clearance(p, walls), d - 1e-6) << f;
    // Through the door: the path crosses the walls' line within it.
    bool through_door = false;
    for (const auto& s : p.segments) {
      if ((s.start.x() - 0.5) * (s.end.x() - 0.5) > 0) continue;
      const double t = (0.5 - s.start.x()) / (s.end.x() - s.start.x());
      through_door = std::abs(s.start.y() + t * (s.end.y() - s.start.y())) < w / 2;
    }
    EXPECT_EQ(through_door, f > 1) << f;
    if (f > 1) {
      EXPECT_LT(p.cost_s, 1.001 * bg::distance(pr.start, pr.goal) / pr.c_u_mps) << "the door";
    }
  }
}

TEST(Planner, AGoalExactlyDcFromAFaceIsReachable) {
  const double d = 9.0;
  const auto box = geometry::make_polygon({{40, -10}, {60, -10}, {60, 10}, {40, 10}});
  Problem pr;
  pr.cb = geometry::grow(box, d);
  pr.start = {0, 30};
  for (const Point goal : {Point(50, 10 + d), Point(40 - d, 0), Point(60 + d, -3)}) {
    pr.goal = goal;
    const Plan p = Planner().plan(pr);
    ASSERT_EQ(p.status, Status::kOk) << goal.x() << "," << goal.y() << ": " << p.reason;
    EXPECT_LT(bg::distance(p.segments.back().end, goal), 1e-9);
    EXPECT_GE(path_clearance(p, MultiPolygon{box}), d - 1e-6);
  }
}

// A random simple polygon: a star around (cx, cy) with n vertices (concave for n > 3).
geometry::Polygon star(std::mt19937_64& rng, double cx, double cy, double r) {
  std::uniform_real_distribution<double> u(0.3, 1.0);
  std::uniform_int_distribution<int> nn(3, 9);
  const int n = nn(rng);
  std::vector<std::array<double, 2>> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * kPi * k / n;
    const double rr = r * u(rng);
    pts.push_back({cx + rr * std::cos(a), cy + rr * std::sin(a)});
  }
  return geometry::make_polygon(pts);
}

Problem random_problem(std::mt19937_64& rng, int obstacles, bool grow) {
  std::uniform_real_distribution<double> ux(20, 280), uy(-100, 100), ur(5, 30), uc(0, 1.2),
      ud(-kPi, kPi);
  std::vector<geometry::Polygon> shapes;
  for (int i = 0; i < obstacles; ++i) shapes.push_back(star(rng, ux(rng), uy(rng), ur(rng)));
  // Two rectangles whose gap is within 1 % of 2 d_c (open or closed by a hair once grown), and
  // two squares that touch along part of an edge.
  const double d_c = 3.0;
  std::uniform_real_distribution<double> hair(-0.01, 0.01), ua(0, kPi);
  auto rect = [](Point c, double a, double l, double w) {
    const double ca = std::cos(a), sa = std::sin(a);
    std::vector<std::array<double, 2>> pts;
    for (const auto& [u, v] : {std::pair{-l, -w}, {l, -w}, {l, w}, {-l, w}})
      pts.push_back({c.x() + u * ca - v * sa, c.y() + u * sa + v * ca});
    return geometry::make_polygon(pts);
  };
  const Point g(ux(rng), uy(rng));
  const double ga = ua(rng), gap = 2 * d_c * (1 + hair(rng)), half = 10 + gap / 2;
  shapes.push_back(
      rect(Point(g.x() - half * std::sin(ga), g.y() + half * std::cos(ga)), ga, 15, 10));
  shapes.push_back(
      rect(Point(g.x() + half * std::sin(ga), g.y() - half * std::cos(ga)), ga, 15, 10));
  const Point t(ux(rng), uy(rng));
  shapes.push_back(rect(t, 0, 5, 5));
  shapes.push_back(rect(Point(t.x() + 10, t.y() + 4), 0, 5, 5));
  Problem pr;
  pr.cb = grow ? geometry::grow(geometry::unite(shapes), d_c) : geometry::unite(shapes);
  pr.start = {0, uy(rng) / 2};
  pr.goal = {300, uy(rng) / 2};
  pr.c_v_mps = uc(rng);
  pr.psi_c_rad = ud(rng);
  return pr;
}

TEST(Planner, CircumscribedCornersCostLittleMoreThanTrueArcs) {
  // The price of polygonal corners: on the shipped scenarios at d_c 10 m, the default 16
  // points per circle against 256 (within 0.0025 % of the true arc), under a cross current.
  for (const char* name : {"fig6a", "fig6b", "fig4_tie", "concave", "basin"}) {
    const auto sc = load(name);
    double cost[2];
    for (int k = 0; k < 2; ++k) {
      geometry::GrowOptions o;
      o.points_per_circle = k == 0 ? 16 : 256;
      Problem pr;
      pr.cb = geometry::grow(sc.obstacle_union(), 10.0, o);
      pr.start = sc.start;
      pr.goal = sc.goal;
      pr.c_v_mps = 0.5;
      pr.psi_c_rad = kPi / 2;
      cost[k] = Planner().plan(pr).cost_s;
    }
    std::printf("[ measure ] %-9s 16 points per circle %.3f s, 256: %.3f s (+%.3f %%)\n", name,
                cost[0], cost[1], 100 * (cost[0] / cost[1] - 1));
    EXPECT_GE(cost[0], cost[1] - 1e-9) << name;        // the polygon lies outside the arc
    EXPECT_LT(cost[0], cost[1] * (1 + 1e-3)) << name;  // within the tie tolerance
  }
}

TEST(Planner, AStarMatchesBruteForceDijkstraOnRandomMaps) {
  std::mt19937_64 rng(2013);
  int compared = 0, unreachable = 0;
  for (int i = 0; i < 300; ++i) {
    const Problem pr = random_problem(rng, 6, i % 2 == 0);
    bool start_free = true, goal_free = true;
    for (const auto& poly : pr.cb) {
      start_free = start_free && !bg::within(pr.start, poly);
      goal_free = goal_free && !bg::within(pr.goal, poly);
    }
    if (!start_free || !goal_free) continue;
    const Search a = astar(pr), d = test::naive_dijkstra(pr);
    if (!std::isfinite(d.cost_s)) {
      EXPECT_FALSE(std::isfinite(a.cost_s)) << "map " << i;
      ++unreachable;
      continue;
    }
    ASSERT_TRUE(std::isfinite(a.cost_s))
        << "map " << i << ": A* found nothing, Dijkstra " << d.cost_s;
    EXPECT_NEAR(a.cost_s, d.cost_s, 1e-9 * d.cost_s) << "map " << i;
    ++compared;
  }
  std::printf("[ measure ] A* = Dijkstra on %d random maps (%d unreachable)\n", compared,
              unreachable);
  EXPECT_GT(compared, 200);
}

TEST(Planner, TheGraphKeptAcrossCyclesGivesTheCostsOfAFreshSearch) {
  // A map that changes by a few obstacles per version (added, removed, moved, grown), with
  // the vehicle moving between versions: the planner that keeps its corner graph must find
  // the cost the full visibility graph gives, every cycle.
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> ux(30, 270), uy(-90, 90), ur(5, 20), u01(0, 1);
  int compared = 0, kept = 0;
  for (int mission = 0; mission < 12; ++mission) {
    std::vector<geometry::Polygon> shapes;
    for (int i = 0; i < 8; ++i) shapes.push_back(star(rng, ux(rng), uy(rng), ur(rng)));
    PlannerParams pp;  // the best path, not a tie ranked first
    pp.tie_tolerance = 0;
    pp.hysteresis = 0;
    Planner planner(pp);
    Plan last;
    Point q(0, uy(rng) / 2);
    const Point goal(300, uy(rng) / 2);
    for (int cycle = 0; cycle < 25; ++cycle) {
      if (cycle > 0 && cycle % 3 == 0) {
        // Changes aimed at what the kept graph knows: an obstacle on a link the last plan
        // found free, the removal of one the path wraps (links it blocked are free now), a
        // random one moved.
        const double r = u01(rng);
        const std::size_t k =
            static_cast<std::size_t>(u01(rng) * static_cast<double>(shapes.size())) % shapes.size();
        if (r < 0.4 && !last.segments.empty()) {
          const auto& seg = last.segments[last.segments.size() / 2];
          shapes.push_back(
              star(rng, (seg.start.x() + seg.end.x()) / 2, (seg.start.y() + seg.end.y()) / 2, 6));
        } else if (r < 0.7 && shapes.size() > 2 && last.segments.size() > 1) {
          const Point wrapped = last.segments.front().end;
          std::size_t nearest = 0;
          for (std::size_t i = 1; i < shapes.size(); ++i) {
            if (bg::distance(wrapped, shapes[i]) < bg::distance(wrapped, shapes[nearest]))
              nearest = i;
          }
          shapes.erase(shapes.begin() + static_cast<std::ptrdiff_t>(nearest));
        } else {
          geometry::Polygon moved;
          bg::transform(shapes[k], moved,
                        bg::strategy::transform::translate_transformer<double, 2, 2>(
                            10 * (u01(rng) - 0.5), 10 * (u01(rng) - 0.5)));
          shapes[k] = moved;
        }
      }
      Problem pr;
      pr.cb = geometry::grow(geometry::unite(shapes), 3.0);
      pr.start = q;
      pr.goal = goal;
      pr.c_v_mps = 0.6;
      pr.psi_c_rad = kPi;
      const Plan p = planner.plan(pr);
      // Inside CB after a change (or on its boundary), or no path: the next mission.
      if (p.status != Status::kOk || !p.reason.empty()) break;
      const Search d = test::naive_dijkstra(pr);
      ASSERT_TRUE(std::isfinite(d.cost_s)) << mission << "/" << cycle;
      EXPECT_NEAR(p.cost_s, d.cost_s, 1e-9 * d.cost_s) << mission << "/" << cycle;
      ++compared;
      last = p;
      // Fly 12 m along the plan.
      double step = 12;
      for (const auto& s : p.segments) {
        const double l = bg::distance(q, s.end);
        if (l >= step) {
          q = Point(q.x() + step * (s.end.x() - q.x()) / l, q.y() + step * (s.end.y() - q.y()) / l);
          break;
        }
        q = s.end;
        step -= l;
      }
    }
    kept += static_cast<int>(planner.graph().stats().links_kept);
  }
  std::printf(
      "[ measure ] kept graph = full graph on %d cycles; %d link verdicts kept over map "
      "changes\n",
      compared, kept);
  EXPECT_GT(compared, 150);
  EXPECT_GT(kept, 0);
}

TEST(Planner, RandomPolygonFuzzingNeverCrashesNorEntersCb) {
  std::mt19937_64 rng(7);
  Planner planner;
  std::uniform_real_distribution<double> any(-50, 350);
  for (int i = 0; i < 200; ++i) {
    Problem pr = random_problem(rng, 1 + i % 12, true);
    if (i % 5 == 0) pr.start = {any(rng), any(rng) / 3};  // anywhere, CB included
    const Plan p = planner.plan(pr);
    EXPECT_FALSE(std::isnan(p.cost_s)) << i;
    EXPECT_FALSE(std::isnan(p.first_heading_rad)) << i;
    if (p.status == Status::kOk) expect_clear(p, pr.cb, "fuzz " + std::to_string(i));
    if (p.status == Status::kEscaping) {
      Plan rest = p;
      rest.segments.erase(rest.segments.begin());
      expect_clear(rest, pr.cb, "fuzz escape " + std::to_string(i));
    }
  }
}

}  // namespace
}  // namespace taut::planning

namespace taut::planning {
namespace {

// The vehicle in a closed loop with idealised sensing: C-obstacles become known within
// `range` of every point it has been (no occlusion), it moves `speed` x 1 s along the plan
// each cycle. Returns the distance flown to the goal (+inf if not reached in `max_s`).
struct Flight {
  bool reached = false;
  double flown_m = 0;
  int wall_cycles = 0;
};
Flight fly_online(const MultiPolygon& truth, Point start, Point goal, PlannerParams pp,
                  double max_s = 4000, double range = 100) {
  Planner planner(pp);
  MultiPolygon seen;
  Point q = start, last_disc(1e9, 1e9);
  Flight f;
  for (double t = 0; t < max_s; t += 1.0) {
    if (bg::distance(q, last_disc) > 10.0) {
      seen = seen.empty()
                 ? MultiPolygon{geometry::sector(q, 0, kPi, 0, range, 33)}
                 : geometry::unite(seen, MultiPolygon{geometry::sector(q, 0, kPi, 0, range, 33)});
      seen = geometry::simplify(seen, 0.5);
      last_disc = q;
    }
    Problem pr;
    bg::intersection(truth, seen, pr.cb);
    pr.known_area = seen;
    pr.start = q;
    pr.goal = goal;
    const Plan p = planner.plan(pr);
    if (p.status == Status::kGoalReached) {
      f.reached = true;
      return f;
    }
    if (p.status == Status::kNoPath || p.segments.empty()) return f;
    if (p.status == Status::kWallFollowing) ++f.wall_cycles;
    double step = 1.5;  // 1.5 m/s for 1 s, along the path
    for (const auto& s : p.segments) {
      const double l = bg::distance(q, s.end);
      if (l >= step) {
        q = Point(q.x() + step * (s.end.x() - q.x()) / l, q.y() + step * (s.end.y() - q.y()) / l);
        f.flown_m += step;
        break;
      }
      q = s.end;
      f.flown_m += l;
      step -= l;
    }
  }
  return f;
}

TEST(WallFollowing, DoublingKeepsTheLongWallFamilyWithinABoundedFactor) {
  // Fig. 5: a wall across the way at x = 100, short on one side, 2 km on the other; the goal
  // 100 m behind it. The optimum in hindsight goes round the short end.
  struct Wall {
    double left, right;  // extent west (negative y) and east of the line start-goal [m]
  };
  const std::vector<Wall> family{{40, 2000}, {150, 2000}, {300, 2000}, {2000, 40}, {2000, 150}};
  double worst = 0;
  for (const auto& w : family) {
    const MultiPolygon truth = geometry::grow(
        geometry::make_polygon({{100, -w.left}, {102, -w.left}, {102, w.right}, {100, w.right}}),
        5.0);
    const Point start(0, 0), goal(200, 0);
    Problem full;
    full.cb = truth;
    full.start = start;
    full.goal = goal;
    Planner offline;
    const double best = offline.plan(full).length_m;
    PlannerParams plain;
    plain.wall_trigger_m = 0;  // the paper's method
    const Flight with = fly_online(truth, start, goal, PlannerParams{});
    const Flight without = fly_online(truth, start, goal, plain);
    const double ratio =
        with.reached ? with.flown_m / best : std::numeric_limits<double>::infinity();
    std::printf(
        "[ measure ] wall %4.0f m left, %4.0f m right: optimum %.0f m; doubling %s %.0f m (ratio "
        "%.2f, %d cycles wall following); plain %s %.0f m\n",
        w.left, w.right, best, with.reached ? "reached in" : "NOT reached,", with.flown_m, ratio,
        with.wall_cycles, without.reached ? "reached in" : "NOT reached,", without.flown_m);
    EXPECT_TRUE(with.reached);
    EXPECT_LE(ratio, 9.0 + 2.0 * PlannerParams{}.wall_trigger_m /
                               best);  // 9-competitive after the trigger
    worst = std::max(worst, ratio);
  }
  std::printf("[ measure ] long-wall family: worst ratio %.2f\n", worst);
}

}  // namespace
}  // namespace taut::planning

namespace taut::planning {
namespace {

// A square spiral of thin walls (their ends overlapping at each turn), `turns` turns, with a
// corridor `f` x 2 d_c wide; the start at its centre, the goal outside it.
Problem spiral(double d_c, double f, int turns) {
  const double w = f * 2 * d_c, t = 1.0, pitch = w + t;
  const double dirs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  double x = 0, y = 0;
  Problem pr;
  for (int i = 0; i < 4 * turns; ++i) {
    const double len = (i / 2 + 1) * pitch;
    const double nx = x + dirs[i % 4][0] * len, ny = y + dirs[i % 4][1] * len;
    const double x0 = std::min(x, nx) - t / 2, x1 = std::max(x, nx) + t / 2;
    const double y0 = std::min(y, ny) - t / 2, y1 = std::max(y, ny) + t / 2;
    pr.obstacles.push_back(geometry::make_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}));
    x = nx;
    y = ny;
  }
  pr.cb = geometry::grow(pr.obstacles, d_c);
  pr.clearance_m = d_c;
  pr.start = {pitch / 2, pitch / 2};
  pr.goal = {(2 * turns + 2) * pitch, (2 * turns + 2) * pitch};
  return pr;
}

// Issue 32, item 3: a spiral corridor 1.58 x 2 d_c wide with 8 turns is found, at the cost of
// the brute-force search over the full visibility graph, and keeps d_c; a corridor narrower
// than 2 d_c is closed.
TEST(Planner, ASpiralCorridorIsFollowedToItsEnd) {
  for (double f : {1.58, 1.02}) {
    const Problem pr = spiral(5.0, f, 8);
    Planner planner;
    const Plan p = planner.plan(pr);
    ASSERT_EQ(p.status, Status::kOk) << f << ": " << p.reason;
    EXPECT_TRUE(p.refused.empty()) << p.refused;
    const Search d = test::naive_dijkstra(pr);
    EXPECT_NEAR(p.cost_s, d.cost_s, 1e-9 * d.cost_s) << f;
    // Out through every turn: longer than the 8 loops' inner perimeter.
    EXPECT_GT(p.length_m, 8 * 4 * (f * 2 * 5.0 + 1.0)) << f;
  }
  Planner planner;
  EXPECT_EQ(planner.plan(spiral(5.0, 0.98, 8)).status, Status::kNoPath);
}

// The same as a round spiral far from the origin: an Archimedean wall of short pieces (each
// its own obstacle, neighbours overlapping at their joints), rotated, at (3e4, -2e4), under a
// current. The path keeps d_c by the independent check and runs the corridor out: no shorter
// than the corridor's inner edge (the wall one turn in, grown by d_c) from the first turn out,
// less 1 % for the pieces' chords.
TEST(Planner, ARoundSpiralOfShortWallsFarFromTheOriginIsFollowedOut) {
  const double d_c = 5.0, pitch = 1.58 * 2 * d_c + 1.0, t = 1.0, rot = 0.7;
  const int turns = 8, per_turn = 24;
  const Point o(3e4, -2e4);
  auto at = [&](double th) {
    const double r = pitch * th / (2 * kPi) + pitch / 2;
    return oracle::Pt{o.x() + r * std::cos(th + rot), o.y() + r * std::sin(th + rot)};
  };
  Problem pr;
  std::vector<oracle::Shape> shapes;
  double inner_m = 0;
  for (int k = 0; k < turns * per_turn; ++k) {
    const oracle::Pt a = at(2 * kPi * k / per_turn), b = at(2 * kPi * (k + 1) / per_turn);
    const double l = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double ux = (b[0] - a[0]) / l * t / 2, uy = (b[1] - a[1]) / l * t / 2;
    if (k >= per_turn)  // the inner edge beside this piece: r - pitch + t / 2 + d_c
      inner_m +=
          2 * kPi / per_turn * (std::hypot(a[0] - o.x(), a[1] - o.y()) - pitch + t / 2 + d_c);
    oracle::Shape s{{{a[0] - ux - uy, a[1] - uy + ux},
                     {b[0] + ux - uy, b[1] + uy + ux},
                     {b[0] + ux + uy, b[1] + uy - ux},
                     {a[0] - ux + uy, a[1] - uy - ux}}};
    shapes.push_back(s);
    pr.obstacles.push_back(geometry::make_polygon(s[0]));
  }
  pr.cb = geometry::grow(pr.obstacles, d_c);
  pr.clearance_m = d_c;
  pr.start = o;
  const oracle::Pt g = at(2 * kPi * (turns + 2));
  pr.goal = Point(g[0], g[1]);
  pr.c_v_mps = 0.3;
  pr.psi_c_rad = 1.0;
  Planner planner;
  const Plan p = planner.plan(pr);
  ASSERT_EQ(p.status, Status::kOk) << p.reason;
  EXPECT_TRUE(p.refused.empty()) << p.refused;
  std::vector<oracle::Pt> path{{p.segments.front().start.x(), p.segments.front().start.y()}};
  for (const auto& seg : p.segments) path.push_back({seg.end.x(), seg.end.y()});
  const oracle::Closest c = oracle::path_clearance(path, shapes);
  EXPECT_GE(c.distance_m, d_c - 1e-6 * d_c) << "segment " << c.segment << ", wall " << c.shape;
  std::printf("[ measure ] round spiral: path %.0f m, the corridor's inner edge %.0f m\n",
              p.length_m, inner_m);
  EXPECT_GT(p.length_m, 0.99 * inner_m);
}

}  // namespace
}  // namespace taut::planning

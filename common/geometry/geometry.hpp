#pragma once
// Planar geometry on Boost.Geometry for obstacles, C-obstacles and sensor footprints.
//
// Coordinates are world NED: x north, y east. An outer ring runs counter-clockwise in (x, y)
// (positive shoelace area; clockwise on a north-up map), holes the other way; rings are
// closed (first point repeated) inside this library and open in the IDL.
//
// Pitfalls of Boost.Geometry this library guards against (../shared/reference/
// fastdds-2.9-notes.md): a wrongly oriented input to buffer gives an empty result with no
// error (every constructor here corrects orientation); round joins multiply vertex counts
// (points per circle are bounded and results simplified); buffer output can be invalid
// (outputs are checked, and repaired or refused).

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/segment.hpp>

#include <array>
#include <string>
#include <vector>

namespace taut::geometry {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Ring = bg::model::ring<Point, false, true>;
using Polygon = bg::model::polygon<Point, false, true>;
using MultiPolygon = bg::model::multi_polygon<Polygon>;
using Segment = bg::model::segment<Point>;
using Box = bg::model::box<Point>;
using Linestring = bg::model::linestring<Point>;

// A polygon from open vertex lists, orientation and closure corrected.
Polygon make_polygon(const std::vector<std::array<double, 2>>& outer,
                     const std::vector<std::vector<std::array<double, 2>>>& holes = {});
Polygon polygon_from_points(const std::vector<Point>& outer);

// Signed shoelace area of an open vertex list: > 0 counter-clockwise in (x, y).
double signed_area(const std::vector<std::array<double, 2>>& pts);

// Where two non-adjacent edges of an open vertex list touch or cross, if anywhere: the
// edge indices (edge i runs from vertex i to i+1) and the point.
struct Crossing {
  std::size_t edge_a = 0, edge_b = 0;
  Point at;
};
bool first_crossing(const std::vector<std::array<double, 2>>& pts, Crossing& out);

// Empty when valid; otherwise what is wrong ("self-intersections", "too few points", ...).
std::string validity_problem(const Polygon& p);
std::string validity_problem(const MultiPolygon& mp);

// How often grow() and unite_grown() had to try another way of uniting (see unite_grown).
struct GrowStats {
  std::size_t retried = 0;   // a union failed its check; another way passed
  std::size_t unmerged = 0;  // no way passed: the parts were kept apart, overlapping
};

struct GrowOptions {
  int points_per_circle = 16;  // corner arcs: at most 2 pi / this per vertex
  // Corners across a door of 2 d to 2 d + 2 corner_tolerance() from another edge (where coarse
  // corners would close a door the true growth leaves open): at most 2 pi / this per vertex,
  // 0.030 % beyond d at 128, so that a door of 1.001 x 2 d between tips stays open.
  int door_points_per_circle = 128;
  GrowStats* stats = nullptr;  // counted into, when given
};

// Per vertex of `shape` (as bg::correct leaves it: the outer ring's, then each hole's, without
// closing repeats): whether
// an edge of `others` or a non-adjacent edge of the shape itself lies 2 d to 2 d + 2
// corner_tolerance(d) from it, so that coarse corners there would close a door.
std::vector<bool> door_corners(const Polygon& shape, double d, const MultiPolygon& others,
                               int points_per_circle);

// Grows by d (the Minkowski sum with a disc of radius d: isotropic growth by d_c), united
// where grown shapes overlap (Fig. 2). Flat sides lie exactly d from their edge; each corner
// is a circumscribed polygonal arc, its vertices at most corner_tolerance() beyond d and its
// sides tangent to the true arc, so every point of the boundary is within [d, d + tolerance]
// of the shape and every point within d is covered. A door of width w between two faces
// stays open exactly when w > 2 d, and between corners or a corner and a face when w > 2 d
// (1 + 0.03 %) (door_points_per_circle). Convex shapes are built directly; others as the union of
// the shape with one convex piece per edge. Every union is checked (unite_grown). Valid
// polygons, outer rings counter-clockwise; the shapes may overlap one another.
MultiPolygon grow(const MultiPolygon& shapes, double d, const GrowOptions& o = {});
MultiPolygon grow(const Polygon& shape, double d, const GrowOptions& o = {});

// d_c where nothing says otherwise: a mission file's example, the modeller's before a
// MissionGoal brings the mission's, `taut plan`, `taut goal` and random batches. The one
// default; everything else takes it from here or requires its own.
inline constexpr double kDefaultClearanceM = 10.0;

// One shape whose door corners are already known (door_corners of it against its neighbours,
// as a C-obstacle builder keeps them): grown with fine arcs there.
MultiPolygon grow(const Polygon& shape, double d, const std::vector<bool>& door_corners,
                  const GrowOptions& o = {});
// How far beyond d a corner vertex of grow() may lie: d (1 / cos(pi / points_per_circle) - 1),
// 1.96 % of d at 16.
double corner_tolerance(double d, int points_per_circle = GrowOptions{}.points_per_circle);

// The check behind every union of grown shapes: empty when `grown` holds every point within d
// of `shape` (the shape lies in it, and no boundary of it comes nearer the shape than
// d - growth_tolerance(d)); otherwise what is wrong.
std::string cover_problem(const Polygon& shape, double d, const MultiPolygon& grown);
// The numerical tolerance of growth: 1 um per metre of d, at least 1 um.
double growth_tolerance(double d);

// What a union of grown shapes must hold: every point within d of `shape`.
struct Clearance {
  const Polygon* shape;
  double d;
};
// The union of grown shapes, checked: valid, and holding every Clearance (cover_problem).
// Boost's overlay (1.74, used without rescaling so that flat sides stay at exactly d) can drop
// a ring or cut a notch where pieces share edges; a union that fails is tried again another
// way (about a local origin, then one part at a time), and when none passes the parts are
// returned as they are: each valid, overlapping where they meet, holding all they must.
MultiPolygon unite_grown(std::vector<MultiPolygon> parts, const std::vector<Clearance>& hold,
                         GrowStats* stats = nullptr);

// Union of polygons (any overlap merges; result valid, outer rings counter-clockwise).
MultiPolygon unite(const std::vector<Polygon>& shapes);
MultiPolygon unite(const MultiPolygon& a, const MultiPolygon& b);

// Douglas-Peucker simplification that keeps validity (falls back to the input).
Polygon simplify(const Polygon& p, double tolerance_m);
MultiPolygon simplify(const MultiPolygon& mp, double tolerance_m);

// The same vertices in the same order, compared exactly (a cache's "has this shape changed").
bool identical(const Polygon& a, const Polygon& b);
bool identical(const MultiPolygon& a, const MultiPolygon& b);

// The box grown by `margin` on every side.
Box widened(const Box& b, double margin);

// Vertices of the outer ring and holes, without the closing repeats.
std::size_t vertex_count(const Polygon& p);
std::size_t vertex_count(const MultiPolygon& mp);

// Boundary points of a polygon every `step_m` along each ring.
std::vector<Point> sample_boundary(const Polygon& p, double step_m);

// Distance from a point to the nearest edge of a polygon (0 inside).
double distance(const Point& q, const MultiPolygon& mp);

// A circular sector (sonar footprint) from apex `o`, heading `psi` (NED), half-angle
// `half_fov`, between ranges r0 and r1, with `arc_points` on each arc.
Polygon sector(const Point& o, double psi, double half_fov, double r0, double r1, int arc_points);

}  // namespace taut::geometry

#include "common/geometry/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <boost/geometry/index/rtree.hpp>

namespace taut::geometry {
namespace bgi = boost::geometry::index;
namespace {

Ring ring_from(const std::vector<std::array<double, 2>>& pts) {
  Ring r;
  for (const auto& p : pts) r.emplace_back(p[0], p[1]);
  return r;
}

}  // namespace

double signed_area(const std::vector<std::array<double, 2>>& pts) {
  double a = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& p = pts[i];
    const auto& q = pts[(i + 1) % pts.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

Polygon make_polygon(const std::vector<std::array<double, 2>>& outer,
                     const std::vector<std::vector<std::array<double, 2>>>& holes) {
  Polygon p;
  p.outer() = ring_from(outer);
  for (const auto& h : holes) p.inners().push_back(ring_from(h));
  bg::correct(p);
  return p;
}

Polygon polygon_from_points(const std::vector<Point>& outer) {
  Polygon p;
  p.outer().assign(outer.begin(), outer.end());
  bg::correct(p);
  return p;
}

bool first_crossing(const std::vector<std::array<double, 2>>& pts, Crossing& out) {
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Segment a({pts[i][0], pts[i][1]}, {pts[(i + 1) % n][0], pts[(i + 1) % n][1]});
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      const Segment b({pts[j][0], pts[j][1]}, {pts[(j + 1) % n][0], pts[(j + 1) % n][1]});
      std::vector<Point> ip;
      bg::intersection(a, b, ip);
      if (!ip.empty()) {
        out = {i, j, ip.front()};
        return true;
      }
    }
  }
  return false;
}

std::string validity_problem(const Polygon& p) {
  std::string why;
  if (bg::is_valid(p, why)) return "";
  return why;
}

std::string validity_problem(const MultiPolygon& mp) {
  std::string why;
  if (bg::is_valid(mp, why)) return "";
  return why;
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

double wrap_2pi(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

// The outward normal's direction of edge a -> b of a counter-clockwise ring (its right side).
double normal_angle(const Point& a, const Point& b) {
  return std::atan2(-(b.x() - a.x()), b.y() - a.y());
}

// The circumscribed polygon of the circle (c, d) between tangent directions `from` and
// `from + sweep`: pieces of at most `step`, each vertex where two neighbouring tangents meet,
// at d / cos(piece / 2). The first and last pieces lie on the tangents at `from` and
// `from + sweep`, so a flat side that ends there continues straight onto the polygon.
void circumscribed_arc(const Point& c, double d, double from, double sweep, double step,
                       std::vector<Point>& out) {
  const int k = std::max(1, static_cast<int>(std::ceil(sweep / step - 1e-9)));
  const double s = sweep / k, r = d / std::cos(s / 2.0);
  for (int j = 0; j < k; ++j) {
    const double a = from + (j + 0.5) * s;
    out.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
}

// The whole circumscribed polygon about (c, d) with a tangent at each of `must` (so it meets
// the flat sides of the edges at c exactly), the rest at most `step` apart.
std::vector<Point> circumscribed_disc(const Point& c, double d, std::vector<double> must,
                                      double step) {
  for (auto& a : must) a = wrap_2pi(a);
  std::sort(must.begin(), must.end());
  std::vector<double> at;
  for (double a : must)
    if (at.empty() || a - at.back() > 1e-12) at.push_back(a);
  if (at.size() > 1 && at.front() + kTwoPi - at.back() <= 1e-12) at.pop_back();
  std::vector<Point> out;
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double next = i + 1 < at.size() ? at[i + 1] : at.front() + kTwoPi;
    circumscribed_arc(c, d, at[i], next - at[i], step, out);
  }
  return out;
}

// Distinct consecutive points of a closed ring, without the closing repeat.
std::vector<Point> open_ring(const Ring& r) {
  std::vector<Point> out;
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    if (out.empty() || bg::comparable_distance(out.back(), r[i]) > 1e-24) out.push_back(r[i]);
  }
  while (out.size() > 1 && bg::comparable_distance(out.back(), out.front()) <= 1e-24)
    out.pop_back();
  return out;
}

double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

bool convex_ccw(const std::vector<Point>& r) {
  const std::size_t n = r.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (cross(r[(i + n - 1) % n], r[i], r[(i + 1) % n]) < 0.0) return false;
  }
  return true;
}

Polygon closed_polygon(std::vector<Point> pts) {
  Polygon p;
  p.outer().assign(pts.begin(), pts.end());
  bg::correct(p);
  return p;
}

// A convex polygon grown directly: each edge moved out by d, each corner a circumscribed arc
// between the two edges' normals. Exact on the flat sides, and convex.
Polygon grow_convex(const std::vector<Point>& r, double d, const std::vector<double>& steps) {
  const std::size_t n = r.size();
  std::vector<Point> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& prev = r[(i + n - 1) % n];
    const Point& p = r[i];
    const Point& next = r[(i + 1) % n];
    const double from = normal_angle(prev, p);
    const double sweep = wrap_2pi(normal_angle(p, next) - from);
    circumscribed_arc(p, d, from, sweep > kTwoPi - 1e-12 ? 0.0 : sweep, steps[i], out);
  }
  return closed_polygon(std::move(out));
}

// Union of many shapes as a balanced tree of pairwise unions (each union's cost grows with
// both operands, so pairing equals keeps the total near n log n).
MultiPolygon unite_all(std::vector<MultiPolygon> parts) {
  if (parts.empty()) return {};
  while (parts.size() > 1) {
    std::vector<MultiPolygon> next;
    for (std::size_t i = 0; i + 1 < parts.size(); i += 2) {
      MultiPolygon u;
      bg::union_(parts[i], parts[i + 1], u);
      next.push_back(std::move(u));
    }
    if (parts.size() % 2 == 1) next.push_back(std::move(parts.back()));
    parts = std::move(next);
  }
  return std::move(parts.front());
}

// Groups of shapes whose boxes overlap, directly or through others (an R-tree and
// union-find): the indices of each group.
std::vector<std::vector<std::size_t>> overlapping_groups(const std::vector<MultiPolygon>& parts) {
  const std::size_t n = parts.size();
  using Entry = std::pair<Box, std::size_t>;
  std::vector<Entry> boxes;
  for (std::size_t i = 0; i < n; ++i) {
    Box b;
    bg::envelope(parts[i], b);
    boxes.push_back({b, i});
  }
  const bgi::rtree<Entry, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::vector<Entry> near;
  for (std::size_t i = 0; i < n; ++i) {
    near.clear();
    tree.query(bgi::intersects(boxes[i].first), std::back_inserter(near));
    for (const auto& [b, j] : near) parent[find(i)] = find(j);
  }
  std::vector<std::vector<std::size_t>> by_root(n), out;
  for (std::size_t i = 0; i < n; ++i) by_root[find(i)].push_back(i);
  for (auto& g : by_root)
    if (!g.empty()) out.push_back(std::move(g));
  return out;
}

// Any polygon's growth in pieces: itself, and one convex piece per edge of every ring, the hull
// of the circumscribed discs at its two ends. Each disc has tangents along both its edges, both
// ways, so a piece's two long sides lie exactly d from its edge; every point within d of the
// polygon lies in some piece, and no piece reaches beyond d / cos(step / 2).
std::vector<MultiPolygon> general_pieces(const Polygon& poly, double d,
                                         const std::vector<double>& steps) {
  std::vector<MultiPolygon> parts;
  parts.push_back(MultiPolygon{poly});
  std::size_t first = 0;  // the ring's first vertex in `steps`
  auto add_ring = [&](const Ring& closed) {
    const std::vector<Point> r = open_ring(closed);
    const std::size_t n = r.size();
    if (n < 2) return;
    std::vector<std::vector<Point>> discs(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double a = normal_angle(r[(i + n - 1) % n], r[i]);
      const double b = normal_angle(r[i], r[(i + 1) % n]);
      discs[i] = circumscribed_disc(r[i], d, {a, a + std::numbers::pi, b, b + std::numbers::pi},
                                    steps[first + i]);
    }
    first += n;
    for (std::size_t i = 0; i < n; ++i) {
      bg::model::multi_point<Point> both;
      both.insert(both.end(), discs[i].begin(), discs[i].end());
      const auto& other = discs[(i + 1) % n];
      both.insert(both.end(), other.begin(), other.end());
      Polygon hull;
      bg::convex_hull(both, hull);
      bg::correct(hull);
      parts.push_back(MultiPolygon{std::move(hull)});
    }
  };
  add_ring(poly.outer());
  for (const auto& h : poly.inners()) add_ring(h);
  return parts;
}

// Drops repeated and collinear vertices: the joints where union output meets two pieces
// along one line, and zero-width spikes (a vertex where the ring runs back along itself).
void tidy(Ring& ring) {
  std::vector<Point> r = open_ring(ring);
  bool changed = true;
  while (changed && r.size() > 3) {
    changed = false;
    for (std::size_t i = 0; i < r.size() && r.size() > 3; ++i) {
      const std::size_t n = r.size();
      const Point& a = r[(i + n - 1) % n];
      const Point& b = r[(i + 1) % n];
      const double la = bg::distance(a, r[i]), lb = bg::distance(r[i], b);
      const double c = std::abs(cross(a, r[i], b));
      const bool back =
          (r[i].x() - a.x()) * (b.x() - r[i].x()) + (r[i].y() - a.y()) * (b.y() - r[i].y()) < 0.0;
      // Straight on within 1 nm of the chord a-b, or straight back (sine of the turn < 1e-8).
      if (back ? c <= 1e-8 * la * lb : c <= 1e-9 * bg::distance(a, b)) {
        r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
      }
    }
  }
  ring.assign(r.begin(), r.end());
  if (!ring.empty()) ring.push_back(ring.front());
}

}  // namespace

double corner_tolerance(double d, int points_per_circle) {
  return d * (1.0 / std::cos(std::numbers::pi / std::max(8, points_per_circle)) - 1.0);
}

double growth_tolerance(double d) { return 1e-6 * std::max(1.0, d); }

std::string cover_problem(const Polygon& shape, double d, const MultiPolygon& grown) {
  const std::vector<Point> outer = open_ring(shape.outer());
  if (outer.empty()) return "";
  if (!bg::covered_by(outer.front(), grown)) return "the shape is not inside its growth";
  const Box near = widened(bg::return_envelope<Box>(shape), 2 * d);
  const double floor_m = d - growth_tolerance(d);
  auto ring_problem = [&](const Ring& r) -> std::string {
    if (r.size() < 2 || bg::disjoint(r, near)) return "";
    const Linestring ls(r.begin(), r.end());
    const double at = bg::distance(shape, ls);
    if (at >= floor_m) return "";
    char b[160];
    std::snprintf(b, sizeof b, "the grown boundary comes within %.9g m of the shape (d %.9g m)", at,
                  d);
    return b;
  };
  for (const auto& g : grown) {
    if (std::string why = ring_problem(g.outer()); !why.empty()) return why;
    for (const auto& h : g.inners())
      if (std::string why = ring_problem(h); !why.empty()) return why;
  }
  return "";
}

namespace {

void tidy_all(MultiPolygon& mp) {
  for (auto& p : mp) {
    tidy(p.outer());
    for (auto& h : p.inners()) tidy(h);
  }
  bg::correct(mp);
}

MultiPolygon translated(const MultiPolygon& mp, double dx, double dy) {
  MultiPolygon out = mp;
  for (auto& p : out) {
    auto move = [&](Ring& r) {
      for (auto& q : r) q = Point(q.x() + dx, q.y() + dy);
    };
    move(p.outer());
    for (auto& h : p.inners()) move(h);
  }
  return out;
}

// Boost's overlay (1.74, without rescaling) now and then drops a ring, cuts a notch or
// returns a self-intersecting ring where pieces share edges or vertices (the repro maps of
// issue 32; 5 % of tests/support/hostile_maps.hpp's maps). Each way of uniting is checked
// against what it must hold; the next is tried when one fails. The ways differ in what
// Boost's rounding meets: the order of the unions and the origin of the coordinates.
constexpr int kWays = 5;
MultiPolygon unite_way(std::vector<MultiPolygon> parts, int way) {
  if (way == 0) return unite_all(std::move(parts));
  if (way == 4) {  // one at a time, in the reverse order
    MultiPolygon acc;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) {
      MultiPolygon u;
      bg::union_(acc, *it, u);
      acc = std::move(u);
    }
    return acc;
  }
  if (way == 3) {  // the balanced tree over the reverse order
    std::reverse(parts.begin(), parts.end());
    return unite_all(std::move(parts));
  }
  // About another origin: every coordinate rounded otherwise.
  Box b;
  bg::envelope(parts.front(), b);
  const double w = std::max(1.0, b.max_corner().x() - b.min_corner().x());
  const double ox = way == 1 ? std::round(b.min_corner().x()) : b.min_corner().x() - 0.37 * w;
  const double oy = way == 1 ? std::round(b.min_corner().y()) : b.min_corner().y() - 0.61 * w;
  for (auto& p : parts) p = translated(p, -ox, -oy);
  return translated(unite_all(std::move(parts)), ox, oy);
}

}  // namespace

MultiPolygon unite_grown(std::vector<MultiPolygon> parts, const std::vector<Clearance>& hold,
                         GrowStats* stats) {
  if (parts.empty()) return {};
  if (parts.size() == 1 && hold.empty()) return std::move(parts.front());
  for (int way = 0; way < kWays; ++way) {
    MultiPolygon u = unite_way(parts, way);
    tidy_all(u);
    bool ok = validity_problem(u).empty();
    for (std::size_t i = 0; ok && i < hold.size(); ++i)
      ok = cover_problem(*hold[i].shape, hold[i].d, u).empty();
    if (ok) {
      if (stats && way > 0) ++stats->retried;
      return u;
    }
  }
  // No union passed: the parts as they are, each valid, overlapping where they meet. They
  // hold everything they must; a planner treats overlapping C-obstacles as their union.
  if (stats) ++stats->unmerged;
  MultiPolygon out;
  for (auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

std::vector<bool> door_corners(const Polygon& shape, double d, const MultiPolygon& others,
                               int points_per_circle) {
  // Every edge near the shape, its own and the others'; for each vertex, an edge across a gap
  // of [2 d, 2 d + both corners' tolerance): a door that coarse corners would close.
  struct Edge {
    Point a, b;
    std::size_t ring = 0, index = 0;  // for the shape's own edges: which, to skip neighbours
    bool own = false;
  };
  const double tol = corner_tolerance(d, points_per_circle);
  const double lo = 2 * d * (1 - 1e-9), hi = 2 * d + 2 * tol;
  std::vector<std::vector<Point>> rings{open_ring(shape.outer())};
  for (const auto& h : shape.inners()) rings.push_back(open_ring(h));
  std::vector<Edge> edges;
  const Box near = widened(bg::return_envelope<Box>(shape), hi);
  for (std::size_t k = 0; k < rings.size(); ++k) {
    for (std::size_t i = 0; i < rings[k].size(); ++i)
      edges.push_back({rings[k][i], rings[k][(i + 1) % rings[k].size()], k, i, true});
  }
  auto add_other = [&](const Ring& r) {
    for (std::size_t i = 0; i + 1 < r.size(); ++i) {
      const Segment e(r[i], r[i + 1]);
      if (bg::intersects(e, near)) edges.push_back({r[i], r[i + 1], 0, 0, false});
    }
  };
  for (const auto& o : others) {
    if (bg::disjoint(o, near)) continue;
    add_other(o.outer());
    for (const auto& h : o.inners()) add_other(h);
  }
  using Entry = std::pair<Box, std::size_t>;
  std::vector<Entry> boxes;
  for (std::size_t i = 0; i < edges.size(); ++i)
    boxes.push_back({bg::return_envelope<Box>(Segment(edges[i].a, edges[i].b)), i});
  const bgi::rtree<Entry, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
  std::vector<bool> fine;
  std::vector<Entry> hits;
  for (std::size_t k = 0; k < rings.size(); ++k) {
    const std::size_t n = rings[k].size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point& v = rings[k][i];
      hits.clear();
      tree.query(bgi::intersects(widened(Box(v, v), hi)), std::back_inserter(hits));
      bool door = false;
      for (std::size_t h = 0; h < hits.size() && !door; ++h) {
        const Edge& e = edges[hits[h].second];
        if (e.own && e.ring == k && (e.index == i || e.index == (i + n - 1) % n)) continue;
        const double at = bg::distance(v, Segment(e.a, e.b));
        door = at >= lo && at < hi;
      }
      fine.push_back(door);
    }
  }
  return fine;
}

namespace {
// One corrected shape of at least 3 vertices; the arc step at each vertex the coarse one, or
// the door one where `doors` says.
MultiPolygon grow_one(const Polygon& p, double d, const std::vector<bool>& doors,
                      const GrowOptions& o) {
  const std::vector<Point> outer = open_ring(p.outer());
  const double coarse = kTwoPi / std::max(8, o.points_per_circle);
  const double fine = kTwoPi / std::max(o.points_per_circle, o.door_points_per_circle);
  std::vector<double> steps;
  for (bool f : doors) steps.push_back(f ? fine : coarse);
  if (p.inners().empty() && convex_ccw(outer)) return MultiPolygon{grow_convex(outer, d, steps)};
  return unite_grown(general_pieces(p, d, steps), {Clearance{&p, d}}, o.stats);
}
}  // namespace

MultiPolygon grow(const MultiPolygon& shapes, double d, const GrowOptions& o) {
  if (shapes.empty()) return {};
  if (!(d > 0.0)) return shapes;
  std::vector<MultiPolygon> grown;
  std::vector<Polygon> sources;
  // Doors with the other shapes near each one.
  using Entry = std::pair<Box, std::size_t>;
  std::vector<Entry> boxes;
  for (std::size_t i = 0; i < shapes.size(); ++i)
    boxes.push_back({bg::return_envelope<Box>(shapes[i]), i});
  const bgi::rtree<Entry, bgi::rstar<16>> tree(boxes.begin(), boxes.end());
  const double reach = 2 * d + 2 * corner_tolerance(d, o.points_per_circle);
  std::vector<Entry> near;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Polygon p = shapes[i];
    bg::correct(p);
    if (open_ring(p.outer()).size() < 3) continue;
    near.clear();
    tree.query(bgi::intersects(widened(boxes[i].first, reach)), std::back_inserter(near));
    MultiPolygon others;
    for (const auto& [b, j] : near)
      if (j != i) others.push_back(shapes[j]);
    grown.push_back(grow_one(p, d, door_corners(p, d, others, o.points_per_circle), o));
    sources.push_back(std::move(p));
  }
  MultiPolygon out;
  for (const auto& g : overlapping_groups(grown)) {
    std::vector<MultiPolygon> parts;
    std::vector<Clearance> hold;
    for (std::size_t i : g) {
      parts.push_back(std::move(grown[i]));
      hold.push_back({&sources[i], d});
    }
    MultiPolygon u =
        g.size() == 1 ? std::move(parts.front()) : unite_grown(std::move(parts), hold, o.stats);
    if (g.size() == 1) tidy_all(u);
    out.insert(out.end(), std::make_move_iterator(u.begin()), std::make_move_iterator(u.end()));
  }
  return out;
}

MultiPolygon grow(const Polygon& shape, double d, const GrowOptions& o) {
  MultiPolygon mp;
  mp.push_back(shape);
  return grow(mp, d, o);
}

MultiPolygon grow(const Polygon& shape, double d, const std::vector<bool>& door_corners,
                  const GrowOptions& o) {
  if (!(d > 0.0)) return MultiPolygon{shape};
  Polygon p = shape;
  bg::correct(p);
  if (open_ring(p.outer()).size() < 3) return {};
  MultiPolygon u = grow_one(p, d, door_corners, o);
  tidy_all(u);
  return u;
}

Box widened(const Box& b, double margin) {
  return Box(Point(b.min_corner().x() - margin, b.min_corner().y() - margin),
             Point(b.max_corner().x() + margin, b.max_corner().y() + margin));
}

MultiPolygon unite(const MultiPolygon& a, const MultiPolygon& b) {
  MultiPolygon out;
  bg::union_(a, b, out);
  bg::correct(out);
  return out;
}

MultiPolygon unite(const std::vector<Polygon>& shapes) {
  MultiPolygon acc;
  for (const auto& s : shapes) {
    MultiPolygon one;
    one.push_back(s);
    acc = acc.empty() ? one : unite(acc, one);
  }
  return acc;
}

Polygon simplify(const Polygon& p, double tol) {
  if (tol <= 0.0) return p;
  Polygon out;
  bg::simplify(p, out, tol);
  bg::correct(out);
  if (!validity_problem(out).empty() || bg::num_points(out.outer()) < 4) return p;
  return out;
}

MultiPolygon simplify(const MultiPolygon& mp, double tol) {
  MultiPolygon out;
  for (const auto& p : mp) out.push_back(simplify(p, tol));
  if (!validity_problem(out).empty()) return mp;
  return out;
}

namespace {
bool identical_ring(const Ring& a, const Ring& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].x() != b[i].x() || a[i].y() != b[i].y()) return false;
  }
  return true;
}
}  // namespace

bool identical(const Polygon& a, const Polygon& b) {
  if (!identical_ring(a.outer(), b.outer()) || a.inners().size() != b.inners().size()) return false;
  for (std::size_t i = 0; i < a.inners().size(); ++i) {
    if (!identical_ring(a.inners()[i], b.inners()[i])) return false;
  }
  return true;
}

bool identical(const MultiPolygon& a, const MultiPolygon& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!identical(a[i], b[i])) return false;
  }
  return true;
}

std::size_t vertex_count(const Polygon& p) {
  std::size_t n = p.outer().empty() ? 0 : p.outer().size() - 1;
  for (const auto& h : p.inners()) n += h.empty() ? 0 : h.size() - 1;
  return n;
}

std::size_t vertex_count(const MultiPolygon& mp) {
  std::size_t n = 0;
  for (const auto& p : mp) n += vertex_count(p);
  return n;
}

namespace {
void sample_ring(const Ring& r, double step, std::vector<Point>& out) {
  for (std::size_t i = 0; i + 1 < r.size(); ++i) {
    const Point& a = r[i];
    const Point& b = r[i + 1];
    const double len = bg::distance(a, b);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k < n; ++k) {
      const double t = static_cast<double>(k) / n;
      out.emplace_back(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()));
    }
  }
}
}  // namespace

std::vector<Point> sample_boundary(const Polygon& p, double step) {
  std::vector<Point> out;
  sample_ring(p.outer(), step, out);
  for (const auto& h : p.inners()) sample_ring(h, step, out);
  return out;
}

double distance(const Point& q, const MultiPolygon& mp) {
  if (mp.empty()) return std::numeric_limits<double>::infinity();
  return bg::distance(q, mp);
}

Polygon sector(const Point& o, double psi, double half_fov, double r0, double r1, int arc_points) {
  std::vector<Point> pts;
  const int n = std::max(2, arc_points);
  for (int i = 0; i < n; ++i) {
    const double a = psi - half_fov + 2.0 * half_fov * i / (n - 1);
    pts.emplace_back(o.x() + r1 * std::cos(a), o.y() + r1 * std::sin(a));
  }
  if (r0 > 0.0) {
    for (int i = n - 1; i >= 0; --i) {
      const double a = psi - half_fov + 2.0 * half_fov * i / (n - 1);
      pts.emplace_back(o.x() + r0 * std::cos(a), o.y() + r0 * std::sin(a));
    }
  } else {
    pts.push_back(o);
  }
  return polygon_from_points(pts);
}

}  // namespace taut::geometry

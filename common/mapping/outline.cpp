#include "common/mapping/outline.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <unordered_map>

#include "common/mapping/cell_key.hpp"

namespace taut::mapping {
namespace bg = boost::geometry;
using geometry::Polygon;
namespace {

// Outline tracing of a bitmap (w x h, row-major by iy, cells (ix, iy) at origin ox, oy):
// boundary edges with the filled cell on the left, linked into rings; at a vertex where two
// cells touch only diagonally the left turn keeps them apart (4-connectivity). Outer rings
// come out counter-clockwise, holes clockwise.
std::vector<std::vector<std::array<int, 2>>> trace(const std::vector<std::uint8_t>& bm, int w,
                                                   int h) {
  auto filled = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && bm[static_cast<std::size_t>(y * w + x)] != 0;
  };
  struct Edge {
    int x0, y0, x1, y1;
    bool used = false;
  };
  std::vector<Edge> edges;
  std::unordered_map<std::int64_t, std::vector<int>> from;
  auto add = [&](int x0, int y0, int x1, int y1) {
    from[key_of(x0, y0)].push_back(static_cast<int>(edges.size()));
    edges.push_back({x0, y0, x1, y1});
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!filled(x, y)) continue;
      if (!filled(x, y - 1)) add(x, y, x + 1, y);
      if (!filled(x + 1, y)) add(x + 1, y, x + 1, y + 1);
      if (!filled(x, y + 1)) add(x + 1, y + 1, x, y + 1);
      if (!filled(x - 1, y)) add(x, y + 1, x, y);
    }
  }
  std::vector<std::vector<std::array<int, 2>>> rings;
  for (std::size_t s = 0; s < edges.size(); ++s) {
    if (edges[s].used) continue;
    std::vector<std::array<int, 2>> ring;
    int e = static_cast<int>(s);
    while (e >= 0 && !edges[static_cast<std::size_t>(e)].used) {
      Edge& cur = edges[static_cast<std::size_t>(e)];
      cur.used = true;
      ring.push_back({cur.x0, cur.y0});
      const int dx = cur.x1 - cur.x0, dy = cur.y1 - cur.y0;
      int next = -1, best_turn = -2;
      for (int cand : from[key_of(cur.x1, cur.y1)]) {
        const Edge& c = edges[static_cast<std::size_t>(cand)];
        if (c.used && cand != static_cast<int>(s)) continue;
        const int cx = c.x1 - c.x0, cy = c.y1 - c.y0;
        const int cross = dx * cy - dy * cx;  // +1 left, 0 straight, -1 right
        if (cross > best_turn) {
          best_turn = cross;
          next = cand;
        }
      }
      if (next == static_cast<int>(s)) break;
      e = next;
    }
    // Drop collinear vertices.
    std::vector<std::array<int, 2>> clean;
    const std::size_t n = ring.size();
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = ring[(i + n - 1) % n];
      const auto& b = ring[i];
      const auto& c = ring[(i + 1) % n];
      if ((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]) != 0) clean.push_back(b);
    }
    if (clean.size() >= 4) rings.push_back(std::move(clean));
  }
  return rings;
}

}  // namespace

std::vector<Polygon> outline_pieces(const std::vector<std::int64_t>& cluster, double c, int L) {
  if (cluster.empty()) return {};
  std::int32_t x0 = std::numeric_limits<std::int32_t>::max(), y0 = x0,
               x1 = std::numeric_limits<std::int32_t>::min(), y1 = x1;
  for (auto k : cluster) {
    x0 = std::min(x0, kx(k));
    x1 = std::max(x1, kx(k));
    y0 = std::min(y0, ky(k));
    y1 = std::max(y1, ky(k));
  }
  // Bitmap with a margin, closed (dilate, then erode) to bridge gaps within L; then every
  // 2 x 2 block whose cells touch only diagonally is filled, so diagonal steps of a
  // slanted wall stay one outline under the 4-connected tracing.
  const int rad = L / 2;
  const int pad = L + 1;
  const int w = x1 - x0 + 1 + 2 * pad, h = y1 - y0 + 1 + 2 * pad;
  std::vector<std::uint8_t> bm(static_cast<std::size_t>(w * h), 0);
  auto at = [&](int x, int y) -> std::uint8_t& { return bm[static_cast<std::size_t>(y * w + x)]; };
  for (auto k : cluster) at(kx(k) - x0 + pad, ky(k) - y0 + pad) = 1;
  if (rad > 0) {
    auto morph = [&](const std::vector<std::uint8_t>& in, bool dilate) {
      std::vector<std::uint8_t> out(in.size(), 0);
      for (int y = rad; y < h - rad; ++y) {
        for (int x = rad; x < w - rad; ++x) {
          bool any = false, all = true;
          for (int dy = -rad; dy <= rad; ++dy) {
            for (int dx = -rad; dx <= rad; ++dx) {
              const bool v = in[static_cast<std::size_t>((y + dy) * w + x + dx)] != 0;
              any = any || v;
              all = all && v;
            }
          }
          out[static_cast<std::size_t>(y * w + x)] = (dilate ? any : all) ? 1 : 0;
        }
      }
      return out;
    };
    const auto closed = morph(morph(bm, true), false);
    for (std::size_t i = 0; i < bm.size(); ++i)
      bm[i] = static_cast<std::uint8_t>(bm[i] | closed[i]);
  }
  for (int y = 0; y + 1 < h; ++y) {
    for (int x = 0; x + 1 < w; ++x) {
      const bool a = at(x, y), b = at(x + 1, y), cc = at(x, y + 1), d = at(x + 1, y + 1);
      if ((a && d && !b && !cc) || (b && cc && !a && !d)) at(x + 1, y) = 1;
    }
  }
  // Outlines: every outer ring with the holes inside it. After the dilation a cluster is
  // normally one outline; should it not be, each piece becomes an obstacle of its own.
  const auto rings = trace(bm, w, h);
  auto to_world = [&](const std::vector<std::array<int, 2>>& r) {
    std::vector<std::array<double, 2>> pts;
    for (const auto& v : r) pts.push_back({(v[0] + x0 - pad) * c, (v[1] + y0 - pad) * c});
    return pts;
  };
  std::vector<Polygon> pieces;
  std::vector<Polygon> holes;
  for (const auto& r : rings) {
    auto pts = to_world(r);
    if (geometry::signed_area(pts) > 0) {
      pieces.push_back(geometry::make_polygon(pts));
    } else {
      holes.push_back(geometry::make_polygon(pts));
    }
  }
  std::sort(pieces.begin(), pieces.end(),
            [](const Polygon& a, const Polygon& b) { return bg::area(a) > bg::area(b); });
  for (auto& hp : holes) {
    for (auto& piece : pieces) {
      if (bg::within(hp.outer().front(), piece)) {
        piece.inners().emplace_back(hp.outer().rbegin(), hp.outer().rend());
        break;
      }
    }
  }
  return pieces;
}

}  // namespace taut::mapping

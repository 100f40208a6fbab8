#pragma once
// Seeded random maps made to break growth and planning: obstacles that touch (shared vertices,
// shared edges) and overlap, comb-shaped concave obstacles with gaps near 2 d_c, frames of
// thin walls, star-shaped concave polygons; d_c from 1 to 50 m; anywhere within +-1e5 m.
// Unlike the project's scenario generator on purpose. Plain arrays (oracle::Shape).
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "tests/support/clearance_oracle.hpp"

namespace taut::test {

struct HostileMap {
  std::vector<oracle::Shape> obstacles;  // each one ring, simple, any orientation
  double d_c = 10;
  oracle::Pt start{}, goal{};
  double c_u = 1.5, c_v = 0, psi_c = 0;
  int family = 0;
  bool usable = false;  // a start and a goal clear of every obstacle by 1.05 d_c were found
};

class HostileMapMaker {
 public:
  explicit HostileMapMaker(unsigned seed) : rng_(seed) {}

  HostileMap make() {
    HostileMap m;
    m.d_c = std::exp(uni(std::log(1.0), std::log(50.0)));
    m.family = static_cast<int>(rng_() % 5);
    const double s = m.d_c * uni(0.3, 5.0);  // the obstacles' scale
    std::vector<std::vector<oracle::Pt>> rings;
    switch (m.family) {
      case 0:
        clusters(rings, s);
        break;
      case 1:
        comb(rings, s, m.d_c);
        break;
      case 2:
        frame(rings, s, m.d_c);
        break;
      case 3:
        stars(rings, s);
        break;
      default:
        clusters(rings, s);
        comb(rings, s, m.d_c);
        frame(rings, s, m.d_c);
        break;
    }
    // Anywhere, turned any way.
    const double far = uni(0, 1) < 0.5 ? 1e5 - 20 * s : 2000;
    const double ox = uni(-far, far), oy = uni(-far, far), a = uni(0, 2 * std::numbers::pi);
    const double ca = std::cos(a), sa = std::sin(a);
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (auto& r : rings) {
      for (auto& p : r) {
        p = {ox + ca * p[0] - sa * p[1], oy + sa * p[0] + ca * p[1]};
        for (int k = 0; k < 2; ++k) {
          lo[k] = std::min(lo[k], p[k]);
          hi[k] = std::max(hi[k], p[k]);
        }
      }
      m.obstacles.push_back({r});
    }
    m.c_v = uni(0, 1) < 0.3 ? 0.0 : uni(0, 0.8) * m.c_u;
    m.psi_c = uni(-std::numbers::pi, std::numbers::pi);
    // Start and goal: outside every C-obstacle (its corners reach 2 % beyond d_c), apart.
    const double margin = 3 * m.d_c;
    auto clear = [&](const oracle::Pt& p) {
      for (const auto& o : m.obstacles)
        if (oracle::point_shape(p, o) < 1.05 * m.d_c) return false;
      return true;
    };
    auto pick = [&](oracle::Pt& p) {
      for (int tries = 0; tries < 60; ++tries) {
        p = {uni(lo[0] - margin, hi[0] + margin), uni(lo[1] - margin, hi[1] + margin)};
        if (clear(p)) return true;
      }
      return false;
    };
    m.usable = pick(m.start) && pick(m.goal) &&
               std::hypot(m.goal[0] - m.start[0], m.goal[1] - m.start[1]) > 10.0;
    return m;
  }

 private:
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }

  // Convex quadrilaterals around a centre, touching (a copied vertex or edge) or overlapping.
  void clusters(std::vector<std::vector<oracle::Pt>>& out, double s) {
    const int n = 2 + static_cast<int>(rng_() % 6);
    for (int i = 0; i < n; ++i) {
      const double cx = uni(-2 * s, 2 * s), cy = uni(-2 * s, 2 * s);
      std::vector<oracle::Pt> q;
      const double a0 = uni(0, 2 * std::numbers::pi);
      for (int k = 0; k < 4; ++k) {
        const double a = a0 + k * std::numbers::pi / 2 + uni(-0.4, 0.4), r = s * uni(0.3, 1.0);
        q.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
      }
      if (!out.empty() && uni(0, 1) < 0.5) {
        // Share a vertex exactly, or a whole edge (two vertices, the other way round).
        const auto& prev = out[rng_() % out.size()];
        const std::size_t j = rng_() % prev.size();
        q[0] = prev[j];
        if (uni(0, 1) < 0.5) q[1] = prev[(j + prev.size() - 1) % prev.size()];
      }
      if (oracle::orient(q[0], q[1], q[2]) * oracle::orient(q[1], q[2], q[3]) > 0 &&
          oracle::orient(q[2], q[3], q[0]) * oracle::orient(q[3], q[0], q[1]) > 0 &&
          oracle::orient(q[0], q[1], q[2]) * oracle::orient(q[2], q[3], q[0]) > 0)
        out.push_back(q);
    }
  }

  // A comb: a back and teeth, the gaps between teeth near 2 d_c.
  void comb(std::vector<std::vector<oracle::Pt>>& out, double s, double d) {
    const int teeth = 2 + static_cast<int>(rng_() % 6);
    const double w = s * uni(0.05, 0.5), gap = 2 * d * uni(0.9, 1.15), len = s * uni(1, 4);
    const double x0 = uni(-s, s), y0 = uni(-s, s);
    std::vector<oracle::Pt> r;
    const double total = teeth * w + (teeth - 1) * gap;
    r.push_back({x0, y0});
    r.push_back({x0 + total, y0});
    for (int t = teeth - 1; t >= 0; --t) {
      const double xl = x0 + t * (w + gap), xr = xl + w;
      r.push_back({xr, y0 + w + len});
      r.push_back({xl, y0 + w + len});
      if (t > 0) {
        r.push_back({xl, y0 + w});
        r.push_back({xl - gap, y0 + w});
      }
    }
    out.push_back(r);  // the back's bottom, then up and down each tooth from the right
  }

  // Four thin walls meeting at the corners of a square (their ends touching or crossing),
  // and a loose wall through a side.
  void frame(std::vector<std::vector<oracle::Pt>>& out, double s, double d) {
    const double side = s * uni(1.5, 5), t = std::min(s, d) * uni(0.02, 0.3);
    const double over = uni(0, 1) < 0.5 ? 0.0 : t;  // ends flush or overlapping
    const double x0 = uni(-s, s), y0 = uni(-s, s);
    auto wall = [&](double ax, double ay, double bx, double by) {
      out.push_back({{ax, ay}, {bx, ay}, {bx, by}, {ax, by}});
    };
    wall(x0 - over, y0, x0 + side + over, y0 + t);
    wall(x0 - over, y0 + side - t, x0 + side + over, y0 + side);
    wall(x0, y0, x0 + t, y0 + side);
    wall(x0 + side - t, y0, x0 + side, y0 + side);
    if (uni(0, 1) < 0.5) {
      const double g = 2 * d * uni(0.95, 1.1);  // a door beside the frame
      wall(x0 + side + g, y0 - side, x0 + side + g + t, y0 + 2 * side);
    }
  }

  // Star-shaped polygons: simple by construction, concave almost always.
  void stars(std::vector<std::vector<oracle::Pt>>& out, double s) {
    const int n = 1 + static_cast<int>(rng_() % 4);
    for (int i = 0; i < n; ++i) {
      const int k = 5 + static_cast<int>(rng_() % 16);
      const double cx = uni(-2 * s, 2 * s), cy = uni(-2 * s, 2 * s);
      // One angle in each of k sectors: gaps under pi, so the outline is simple.
      std::vector<double> a;
      for (int j = 0; j < k; ++j) a.push_back(2 * std::numbers::pi * (j + uni(0.1, 0.9)) / k);
      std::vector<oracle::Pt> r;
      for (double ang : a) {
        const double rr = s * uni(0.1, 1.2);
        r.push_back({cx + rr * std::cos(ang), cy + rr * std::sin(ang)});
      }
      out.push_back(r);
    }
  }

  std::mt19937_64 rng_;
};

}  // namespace taut::test

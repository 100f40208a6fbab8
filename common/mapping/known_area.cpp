#include "common/mapping/known_area.hpp"

#include <cmath>
#include <numbers>

#include "common/mapping/cell_key.hpp"

namespace taut::mapping {
namespace bg = boost::geometry;
using geometry::Point;

bool KnownArea::add(const SonarScan& s, const Pose& pose) {
  if (have_pose_) {
    const double moved = std::hypot(pose.x_m - last_.x_m, pose.y_m - last_.y_m);
    const double turned =
        std::abs(std::remainder(pose.psi_rad - last_.psi_rad, 2.0 * std::numbers::pi)) * 180.0 /
        std::numbers::pi;
    if (moved < p_.min_move_m && turned < p_.min_turn_deg) return false;
  }
  have_pose_ = true;
  last_ = pose;
  const geometry::Polygon fp = geometry::sector({pose.x_m, pose.y_m}, pose.psi_rad, s.fov_rad / 2.0,
                                                s.range_min_m, s.range_max_m, 13);
  // Only the tiles under the footprint change. Each keeps its part of the known area over the
  // tile widened by a margin (simplification moves edges inward by at most its tolerance, so
  // the widened part still covers the tile), and publishes that part cut to the tile exactly.
  const double tol = p_.simplify_m;
  const double margin = 2.0 * tol + 1.0;
  geometry::Box fb;
  bg::envelope(fp, fb);
  const auto tile_index = [](double v) {
    return static_cast<std::int32_t>(std::floor(v / kTile_m));
  };
  for (std::int32_t tx = tile_index(fb.min_corner().x()); tx <= tile_index(fb.max_corner().x());
       ++tx) {
    for (std::int32_t ty = tile_index(fb.min_corner().y()); ty <= tile_index(fb.max_corner().y());
         ++ty) {
      const geometry::Box box(Point(tx * kTile_m, ty * kTile_m),
                              Point((tx + 1) * kTile_m, (ty + 1) * kTile_m));
      geometry::MultiPolygon part;
      bg::intersection(fp, geometry::widened(box, margin), part);
      if (part.empty()) continue;
      Tile& tile = tiles_[key_of(tx, ty)];
      tile.wide = tile.wide.empty() ? part : geometry::unite(tile.wide, part);
      tile.wide = geometry::simplify(tile.wide, tol);
      tile.piece.clear();
      bg::intersection(tile.wide, box, tile.piece);
    }
  }
  return true;
}

geometry::MultiPolygon KnownArea::pieces() const {
  geometry::MultiPolygon out;
  for (const auto& [key, tile] : tiles_)
    out.insert(out.end(), tile.piece.begin(), tile.piece.end());
  return out;
}

}  // namespace taut::mapping

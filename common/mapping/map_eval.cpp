#include "common/mapping/map_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace taut::mapping {
namespace bg = boost::geometry;
using geometry::MultiPolygon;
using geometry::Point;

void SeenBoundary::add(const Point& p) {
  const auto ix = static_cast<std::int64_t>(std::floor(p.x() / res_));
  const auto iy = static_cast<std::int64_t>(std::floor(p.y() / res_));
  if (keys_.insert((ix << 32) ^ (iy & 0xffffffff)).second) points_.push_back(p);
}

EvalResult evaluate(const Map& map, const std::vector<TruthObstacle>& truth,
                    const std::vector<Point>& seen, double tol, std::size_t min_points) {
  EvalResult r;
  MultiPolygon modelled;
  for (const auto& o : map.obstacles) modelled.push_back(o.shape);
  MultiPolygon united_model =
      geometry::unite(std::vector<geometry::Polygon>(modelled.begin(), modelled.end()));
  std::vector<geometry::Polygon> truth_shapes;
  for (const auto& t : truth) truth_shapes.push_back(t.shape);
  const MultiPolygon true_union = geometry::unite(truth_shapes);

  // Coverage and the boundary -> model half of the Hausdorff distance.
  r.seen_points = seen.size();
  std::size_t covered = 0;
  std::vector<std::size_t> per_obstacle(truth.size(), 0), per_obstacle_covered(truth.size(), 0);
  for (const auto& p : seen) {
    const double d = geometry::distance(p, united_model);
    if (d <= tol) ++covered;
    r.hausdorff_m = std::max(r.hausdorff_m, d);
    // Which true obstacle this point belongs to: the nearest.
    std::size_t best = 0;
    double best_d = 1e300;
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const double di = bg::distance(p, truth[i].shape);
      if (di < best_d) {
        best_d = di;
        best = i;
      }
    }
    if (!truth.empty()) {
      ++per_obstacle[best];
      if (d <= tol) ++per_obstacle_covered[best];
    }
  }
  r.covered_fraction =
      seen.empty() ? 1.0 : static_cast<double>(covered) / static_cast<double>(seen.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (per_obstacle[i] < min_points) continue;
    ++r.obstacles_seen;
    if (per_obstacle_covered[i] == 0) r.unmodelled.push_back(truth[i].name);
  }

  // Model outline -> truth half of the Hausdorff distance (modelled vertices only).
  for (const auto& o : map.obstacles) {
    if (o.known_a_priori) continue;
    for (const auto& v : o.shape.outer()) {
      r.hausdorff_m =
          std::max(r.hausdorff_m, true_union.empty() ? 0.0 : bg::distance(v, true_union));
    }
  }

  // False area: modelled, farther than tol from any true obstacle, inside the known area.
  r.known_area_m2 = bg::area(map.known_area);
  if (!united_model.empty()) {
    const MultiPolygon near_truth = geometry::grow(true_union, tol);
    MultiPolygon outside;
    if (near_truth.empty()) {
      outside = united_model;
    } else {
      bg::difference(united_model, near_truth, outside);
    }
    // Piece by piece: the known area's tiles share borders.
    for (const auto& piece : map.known_area) {
      MultiPolygon in;
      bg::intersection(outside, piece, in);
      r.false_area_m2 += bg::area(in);
    }
  }
  r.false_fraction = r.known_area_m2 > 0 ? r.false_area_m2 / r.known_area_m2 : 0.0;
  return r;
}

std::string to_string(const EvalResult& r) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "seen boundary %zu points, covered %.2f %%, false area %.1f m2 (%.3f %% of %.0f m2 "
                "known), Hausdorff %.2f m, obstacles seen %d, unmodelled %zu",
                r.seen_points, 100.0 * r.covered_fraction, r.false_area_m2,
                100.0 * r.false_fraction, r.known_area_m2, r.hausdorff_m, r.obstacles_seen,
                r.unmodelled.size());
  return buf;
}

}  // namespace taut::mapping

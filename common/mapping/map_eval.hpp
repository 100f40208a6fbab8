#pragma once
// The modelled map against the truth (issue: "measuring the model against the truth"):
//   coverage     share of the seen true boundary lying within `tolerance_m` of a modelled
//                obstacle (the seen boundary: the true first hits of the sonar's beams);
//   false area   modelled area farther than `tolerance_m` from every true obstacle, inside
//                the known area, and its share of the known area;
//   Hausdorff    the larger of: seen boundary -> model, model outline -> true obstacles;
//   unmodelled   true obstacles with a seen boundary (>= min_points) and no modelled
//                obstacle within `tolerance_m`.

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "common/geometry/geometry.hpp"
#include "common/mapping/modeller.hpp"

namespace taut::mapping {

struct TruthObstacle {
  std::string name;
  geometry::Polygon shape;
};

struct EvalResult {
  std::size_t seen_points = 0;
  double covered_fraction = 0;
  double false_area_m2 = 0;
  double known_area_m2 = 0;
  double false_fraction = 0;
  double hausdorff_m = 0;
  int obstacles_seen = 0;
  std::vector<std::string> unmodelled;
};

// Collects seen boundary points, deduplicated on a grid of `resolution_m`.
class SeenBoundary {
 public:
  explicit SeenBoundary(double resolution_m = 0.25) : res_(resolution_m) {}
  void add(const geometry::Point& p);
  const std::vector<geometry::Point>& points() const { return points_; }

 private:
  double res_;
  std::unordered_set<std::int64_t> keys_;
  std::vector<geometry::Point> points_;
};

EvalResult evaluate(const Map& map, const std::vector<TruthObstacle>& truth,
                    const std::vector<geometry::Point>& seen_boundary, double tolerance_m = 1.0,
                    std::size_t min_points = 10);

std::string to_string(const EvalResult& r);

}  // namespace taut::mapping

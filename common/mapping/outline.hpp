#pragma once
// A cluster of evidence-grid cells as polygons: the cells' bitmap closed (dilate, then erode)
// to bridge gaps of up to `link_cells`, diagonal steps filled so that a slanted wall stays one
// piece, traced into rectilinear outlines (concave shapes and one-sided walls stay thin), each
// outer ring with the holes inside it.

#include <cstdint>
#include <vector>

#include "common/geometry/geometry.hpp"

namespace taut::mapping {

// The outline pieces of `cells` (keys of cell_key.hpp, `cell_m` a side), largest first, in
// world coordinates on the cells' corners. Normally one; every piece is kept.
std::vector<geometry::Polygon> outline_pieces(const std::vector<std::int64_t>& cells, double cell_m,
                                              int link_cells);

}  // namespace taut::mapping

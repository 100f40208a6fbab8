#pragma once
// The one place taut-modeller touches both the IDL types and the mapping types.
#include "common/mapping/modeller.hpp"
#include "taut/msg/obstacle_map.h"
#include "taut/msg/sonar_image.h"

namespace taut::components {
mapping::SonarScan scan_of(const msg::SonarImage& img);
msg::Polygon to_msg(const geometry::Polygon& p);
msg::ObstacleMap to_msg(const mapping::Map& m);
}  // namespace taut::components

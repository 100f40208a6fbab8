#pragma once
// The one place taut-modeller touches both the IDL types and the mapping types.
#include "common/mapping/modeller.hpp"
#include "components/common/polygon_msgs.hpp"
#include "taut/msg/obstacle_map.h"
#include "taut/msg/sonar_image.h"

namespace taut::components {
mapping::SonarScan scan_of(const msg::SonarImage& img);
msg::ObstacleMap to_msg(const mapping::Map& m);
}  // namespace taut::components

#pragma once
// The one place taut-sonar touches both the IDL types and the emulator's types.
#include "common/sonar/sonar.hpp"
#include "taut/msg/sonar_image.h"

namespace taut::components {
msg::SonarImage to_msg(const sonar::Frame& f, const sonar::SonarParams& p);
}  // namespace taut::components

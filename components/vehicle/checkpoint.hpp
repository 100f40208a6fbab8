#pragma once
// The vehicle simulator's checkpoint file: one `key value` per line, every key required, so a
// restarted taut-vehicle continues the flight instead of starting again at the scenario's start
// (once a kill -9 moved the vehicle from (132, 34) to (0, 0) mid-mission).

#include <optional>
#include <string>
#include <string_view>

#include "components/vehicle/vehicle_node.hpp"

namespace taut::components {

std::string checkpoint_text(const VehicleCheckpoint& c);
// Throws std::runtime_error naming `path`, the line and the key for a malformed checkpoint.
VehicleCheckpoint parse_checkpoint(std::string_view text, const std::string& path);

// Writes `path` whole or not at all (a sibling temporary file renamed over it), so a
// simulator killed mid-write leaves the previous checkpoint. Throws on an I/O error.
void save_checkpoint(const std::string& path, const VehicleCheckpoint& c);
// nullopt when `path` does not exist; throws for one that cannot be read or parsed.
std::optional<VehicleCheckpoint> load_checkpoint(const std::string& path);

}  // namespace taut::components

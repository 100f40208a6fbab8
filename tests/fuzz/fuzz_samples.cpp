// Fuzz target: every IDL sample as it comes off the network. The first byte picks the type;
// the rest is decoded as its CDR, validated as a reader does (dds::validate_sample) and, when
// valid, printed as JSON and text as `taut topic echo` does. Decoding may fail and validation
// may refuse; neither may crash, hang or trip a sanitizer.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "common/dds/cdr.hpp"
#include "common/dds/msg_codec.hpp"

namespace {
template <class T>
void take(const std::vector<std::uint8_t>& bytes) {
  T s;
  if (!taut::dds::from_cdr(bytes, s)) return;
  if (!taut::dds::validate_sample(s).empty()) return;
  (void)taut::dds::to_json(s);
  (void)taut::dds::to_text(s, 8);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::vector<std::uint8_t> bytes(data + 1, data + size);
  switch (data[0] % 8) {
    case 0:
      take<taut::msg::VehicleState>(bytes);
      break;
    case 1:
      take<taut::msg::SonarImage>(bytes);
      break;
    case 2:
      take<taut::msg::ObstacleMap>(bytes);
      break;
    case 3:
      take<taut::msg::PlannedPath>(bytes);
      break;
    case 4:
      take<taut::msg::ActuatorCommand>(bytes);
      break;
    case 5:
      take<taut::msg::MissionGoal>(bytes);
      break;
    case 6:
      take<taut::msg::Health>(bytes);
      break;
    case 7:
      take<taut::msg::Contact>(bytes);
      break;
  }
  return 0;
}

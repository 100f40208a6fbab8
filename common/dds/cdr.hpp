#pragma once
// A sample to and from its CDR bytes (with the encapsulation header), as DDS puts it on the
// wire: for recordings, replay and byte-level tests.

#include <cstdint>
#include <vector>

#include "common/dds/checked_type.hpp"
#include "common/dds/types.hpp"

namespace taut::dds {

// One type support per thread and type: constructing one computes the type's maximum
// serialized size, which for nested unbounded sequences costs milliseconds (8.5 ms for a
// 50-obstacle ObstacleMap), far more than the serialization itself.
template <Message T>
typename MsgTraits<T>::PubSub& type_support() {
  static thread_local typename MsgTraits<T>::PubSub ps;
  return ps;
}

template <Message T>
std::vector<std::uint8_t> to_cdr(const T& sample) {
  auto& ps = type_support<T>();
  // serialize() takes void* but only reads the sample (it calls the const T::serialize).
  void* data = const_cast<T*>(&sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(ps.getSerializedSizeProvider(data)());
  if (!ps.serialize(data, &payload)) return {};
  return {payload.data, payload.data + payload.length};
}

// False for bytes that do not decode as T (the sample is then unspecified).
template <Message T>
bool from_cdr(const std::vector<std::uint8_t>& bytes, T& out) {
  auto& ps = type_support<T>();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  try {
    return ps.deserialize(&payload, &out);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace taut::dds

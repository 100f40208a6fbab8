#pragma once
// A sample to and from its CDR bytes (with the encapsulation header), as DDS puts it on the
// wire: for recordings, replay and byte-level tests.

#include <cstdint>
#include <vector>

#include "common/dds/checked_type.hpp"
#include "common/dds/types.hpp"

namespace taut::dds {

template <Message T>
std::vector<std::uint8_t> to_cdr(const T& sample) {
  typename MsgTraits<T>::PubSub ps;
  T copy = sample;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(ps.getSerializedSizeProvider(&copy)());
  if (!ps.serialize(&copy, &payload)) return {};
  return {payload.data, payload.data + payload.length};
}

// False for bytes that do not decode as T (the sample is then unspecified).
template <Message T>
bool from_cdr(const std::vector<std::uint8_t>& bytes, T& out) {
  typename MsgTraits<T>::PubSub ps;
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

#pragma once
// The generated type support, made safe against malformed payloads from the network: any
// exception while deserializing (a sequence length beyond the payload, a truncated buffer)
// becomes a refused sample, counted per thread so the reader that took it can count it.

#include <fastdds/dds/topic/TypeSupport.hpp>

#include <cstdint>

#include "common/dds/types.hpp"

namespace taut::dds {

namespace detail {
// Deserialization failures seen by the calling thread (DDS deserializes inside take()).
std::uint64_t& thread_deserialize_failures();
}  // namespace detail

template <Message T>
class CheckedType : public MsgTraits<T>::PubSub {
  using Base = typename MsgTraits<T>::PubSub;

 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    bool ok = false;
    try {
      ok = Base::deserialize(payload, data);
    } catch (...) {
      ok = false;
    }
    if (!ok) ++detail::thread_deserialize_failures();
    return ok;
  }
};

template <Message T>
eprosima::fastdds::dds::TypeSupport checked_type_support() {
  return eprosima::fastdds::dds::TypeSupport(new CheckedType<T>());
}

}  // namespace taut::dds

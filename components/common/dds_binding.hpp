#pragma once
// A component's binding of its node to DDS: a reader's waiting samples into the node's
// Inputs, and the node's outputs to a writer (docs/architecture.md).

#include <optional>

#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/component.hpp"
#include "components/common/provenance.hpp"

namespace taut::components {

// The newest sample waiting at `reader` into `into` (older ones are dropped); true if one came.
template <class T>
bool take_latest(dds::Reader<T>& reader, std::optional<T>& into, double now_s) {
  T sample;
  if (!reader.take_latest(sample, now_s)) return false;
  into = std::move(sample);
  return true;
}

// An Emit that writes to `writer`, stamped with the executor's clock at the moment it goes out.
template <class T>
Emit<T> write_to(dds::Writer<T>& writer, const runtime::Context& ctx) {
  return [&writer, &ctx](T& sample, const Provenance& from) {
    const double t = ctx.now();
    writer.write(sample, t, from.ping_or(t), from.nav_or(t));
    return t;
  };
}

}  // namespace taut::components

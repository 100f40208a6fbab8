#pragma once
// Where a published sample's data came from (idl/common.idl, SampleHeader): the sonar ping it
// derives from, carried unchanged down the chain, and the navigation state it used. A node
// says it; the shell hands it to the writer with the stamp of the moment it publishes, which
// also stands for a source there is none of. Stamps are copied, never recomputed or clamped:
// a ping is followed down the chain by equality, and another host's clock ahead of ours shows
// as a negative age rather than being hidden.

#include <functional>
#include <optional>

namespace taut::components {

struct Provenance {
  std::optional<double> ping_s;  // [s, sim time] SampleHeader.source_stamp_s; none: no ping
  std::optional<double> nav_s;   // [s, sim time] SampleHeader.nav_stamp_s; none: no state
  double ping_or(double stamp_s) const { return ping_s.value_or(stamp_s); }
  double nav_or(double stamp_s) const { return nav_s.value_or(stamp_s); }
};

// Where a node's cycle sends an output: its binding (the component's DDS writer, or `taut sim`
// handing it to the readers in process) stamps the sample's header with `from` and the moment it
// goes out, sends it, and returns that stamp [s, sim time].
template <class T>
using Emit = std::function<double(T& sample, const Provenance& from)>;

}  // namespace taut::components

#pragma once
// Where a published sample's data came from (idl/common.idl, SampleHeader): the sonar ping it
// derives from, carried unchanged down the chain, and the navigation state it used. A node
// says it; the shell hands it to the writer with the stamp of the moment it publishes.

namespace taut::components {

struct Provenance {
  double ping_s = 0.0;  // [s, sim time] SampleHeader.source_stamp_s
  double nav_s = 0.0;   // [s, sim time] SampleHeader.nav_stamp_s
};

}  // namespace taut::components

#pragma once
// The reaction of the chain, traced by the header stamps (idl/common.idl): every sample
// derived from a sonar ping carries the ping's stamp as its source, unchanged from the
// SonarImage through the ObstacleMap and the PlannedPath to the ActuatorCommand. For each
// ping, the first map, path and command derived from it give the latency of each hop and the
// reaction: the ping to the first command that steers by it.

#include <cstddef>
#include <vector>

namespace taut::analysis {

// A sample's header stamps [s, sim time].
struct Stamped {
  double stamp_s = 0;   // SampleHeader.stamp_s: when it was published
  double source_s = 0;  // SampleHeader.source_stamp_s: the ping it derives from
};

struct ChainLatency {
  // Per ping that reached that far [s, sim time]; in ping order.
  std::vector<double> ping_to_map_s;      // the first map's stamp less the ping's
  std::vector<double> map_to_path_s;      // the first path's stamp less that map's
  std::vector<double> path_to_command_s;  // the first command's stamp less that path's
  std::vector<double> reaction_s;         // the first command's stamp less the ping's
  std::size_t pings = 0;                  // pings considered
};

// `pings`: ping stamps; `maps`, `paths`, `commands`: the samples derived from pings (paths
// planned on a map, commands sent while tracking a path), each in any order. Only pings
// within [from_s, to_s] count.
ChainLatency trace_chain(const std::vector<double>& pings, const std::vector<Stamped>& maps,
                         const std::vector<Stamped>& paths, const std::vector<Stamped>& commands,
                         double from_s, double to_s);

}  // namespace taut::analysis

#include "common/analysis/chain_latency.hpp"

#include <map>

namespace taut::analysis {
namespace {

// The earliest stamp of the samples derived from each source.
std::map<double, double> first_by_source(const std::vector<Stamped>& samples) {
  std::map<double, double> first;
  for (const auto& s : samples) {
    auto [it, inserted] = first.emplace(s.source_s, s.stamp_s);
    if (!inserted && s.stamp_s < it->second) it->second = s.stamp_s;
  }
  return first;
}

}  // namespace

ChainLatency trace_chain(const std::vector<double>& pings, const std::vector<Stamped>& maps,
                         const std::vector<Stamped>& paths, const std::vector<Stamped>& commands,
                         double from_s, double to_s) {
  const auto map_of = first_by_source(maps), path_of = first_by_source(paths),
             command_of = first_by_source(commands);
  ChainLatency out;
  // Stamps are copied, never recomputed, down the chain: equality is exact.
  for (const double ping : pings) {
    if (ping < from_s || ping > to_s) continue;
    ++out.pings;
    const auto m = map_of.find(ping);
    if (m == map_of.end()) continue;
    out.ping_to_map_s.push_back(m->second - ping);
    const auto p = path_of.find(ping);
    if (p == path_of.end()) continue;
    out.map_to_path_s.push_back(p->second - m->second);
    const auto c = command_of.find(ping);
    if (c == command_of.end()) continue;
    out.path_to_command_s.push_back(c->second - p->second);
    out.reaction_s.push_back(c->second - ping);
  }
  return out;
}

}  // namespace taut::analysis

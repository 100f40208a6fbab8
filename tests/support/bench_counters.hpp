#pragma once
// Per-iteration times of a benchmark as p50/p99/max counters (milliseconds).
#include <benchmark/benchmark.h>

#include <vector>

#include "common/util/stats.hpp"

namespace taut::test {

inline void add_percentiles(benchmark::State& state, const std::vector<double>& seconds) {
  const util::Summary s = util::summarize(seconds);
  state.counters["p50_ms"] = s.p50 * 1e3;
  state.counters["p99_ms"] = s.p99 * 1e3;
  state.counters["max_ms"] = s.max * 1e3;
}

}  // namespace taut::test

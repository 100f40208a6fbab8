// Perf tier: replanning in flight (issue 16's budget: p99 <= 1 ms at 1,000 C-obstacle vertices
// and <= 10 ms at 10,000). On the seeded random fields of bench_planning, with a head-on
// current, a vehicle flies each mission along its own plan, 10 m per cycle, and every 5th
// cycle one C-obstacle is replaced by a copy moved 0.5 m (the modeller re-modelling it). Each
// cycle is one Planner::plan on the map of that moment.
//
// Reported per size: the first plan of each mission on a map the planner has not seen
// (cold_ms), the percentiles of the cycles after it, and `mismatches`: every 10th cycle the
// plan is compared with a fresh planner's on the same problem (costs to 1e-9; hysteresis off
// so that both choose by the same rules). After the runs, the growth exponent of p50 and p99
// between sizes. Only Planner's public interface is used, so this file also builds against
// an older planner for a side-by-side run.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>

#include "common/planning/planner.hpp"
#include "common/util/stats.hpp"
#include "tests/support/planning_maps.hpp"

namespace {
using namespace taut;
using Clock = std::chrono::steady_clock;
namespace bg = boost::geometry;

struct Result {
  double vertices = 0, p50 = 0, p99 = 0;
};
std::map<int, Result>& results() {
  static std::map<int, Result> r;
  return r;
}

geometry::Point advance(const planning::Plan& p, geometry::Point q, double step) {
  for (const auto& s : p.segments) {
    const double l = bg::distance(q, s.end);
    if (l >= step) {
      return {q.x() + step * (s.end.x() - q.x()) / l, q.y() + step * (s.end.y() - q.y()) / l};
    }
    q = s.end;
    step -= l;
  }
  return q;
}

void BM_Replan(benchmark::State& state) {
  const int target = static_cast<int>(state.range(0));
  const test::Map& m = test::map_for(target);
  planning::PlannerParams pp;
  pp.hysteresis = 0;
  std::vector<double> warm, cold;
  double mismatches = 0, compared = 0;
  for (auto _ : state) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> y(-200, 200), u01(0, 1);
    for (int mission = 0; mission < 2; ++mission) {
      geometry::MultiPolygon cb = m.cb;
      planning::Planner planner(pp);
      geometry::Point q(0, y(rng));
      const geometry::Point goal(1200, y(rng));
      for (int cycle = 0; cycle < 120; ++cycle) {
        if (cycle > 0 && cycle % 5 == 0) {
          auto& poly =
              cb[static_cast<std::size_t>(u01(rng) * static_cast<double>(cb.size())) % cb.size()];
          geometry::Polygon moved;
          bg::transform(poly, moved,
                        bg::strategy::transform::translate_transformer<double, 2, 2>(0.5, 0.0));
          poly = moved;
        }
        planning::Problem pr;
        pr.cb = cb;
        pr.start = q;
        pr.goal = goal;
        pr.c_v_mps = 0.5144;
        pr.psi_c_rad = 3.14159265358979;
        const auto t0 = Clock::now();
        const planning::Plan p = planner.plan(pr);
        const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
        (cycle == 0 ? cold : warm).push_back(dt);
        if (p.status == planning::Status::kGoalReached || p.segments.empty()) break;
        if (cycle % 10 == 5) {
          const planning::Plan fresh = planning::Planner(pp).plan(pr);
          ++compared;
          if (std::abs(fresh.cost_s - p.cost_s) > 1e-9 * std::max(1.0, fresh.cost_s)) ++mismatches;
        }
        q = advance(p, q, 10.0);
      }
    }
  }
  const util::Summary w = util::summarize(warm), c = util::summarize(cold);
  state.counters["cb_vertices"] = static_cast<double>(m.vertices);
  state.counters["cycles"] = static_cast<double>(warm.size());
  state.counters["p50_ms"] = w.p50 * 1e3;
  state.counters["p99_ms"] = w.p99 * 1e3;
  state.counters["max_ms"] = w.max * 1e3;
  state.counters["cold_ms"] = c.p50 * 1e3;
  state.counters["compared"] = compared;
  state.counters["mismatches"] = mismatches;
  results()[target] = {static_cast<double>(m.vertices), w.p50, w.p99};
}
BENCHMARK(BM_Replan)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  const auto& r = results();
  for (auto a = r.begin(); a != r.end(); ++a) {
    const auto b = std::next(a);
    if (b == r.end()) break;
    const double k = std::log(b->second.vertices / a->second.vertices);
    std::printf("growth exponent %d -> %d vertices: p50 n^%.2f, p99 n^%.2f\n", a->first, b->first,
                std::log(b->second.p50 / a->second.p50) / k,
                std::log(b->second.p99 / a->second.p99) / k);
  }
  return 0;
}

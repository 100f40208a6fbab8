// Perf tier: one replanning cycle (Planner::plan: the graph, three A* searches for the ties)
// against C-obstacle vertex count, 100 / 1,000 / 10,000, on seeded random fields, with the
// textbook baseline (full visibility graph + Dijkstra) on the same maps side by side.
// Each iteration plans from a different start; p50/p99/max are reported as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <random>

#include "common/geometry/geometry.hpp"
#include "common/planning/planner.hpp"
#include "tests/support/bench_counters.hpp"
#include "tests/support/naive_dijkstra.hpp"
#include "tests/support/planning_maps.hpp"

namespace {
using namespace taut;
using Clock = std::chrono::steady_clock;
using test::Map;
using test::map_for;

// `vessels` moving obstacles (20 x 8 m, 0.3 to 1.5 m/s, any direction, velocity sigma
// 0.05 m/s) scattered over the field, drawn afresh for each iteration (issue 36's budget: 20
// beside 1,000 C-obstacle vertices, p99 at most 5 ms).
std::vector<planning::MovingObstacle> draw_vessels(std::mt19937_64& rng, int vessels) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<planning::MovingObstacle> out;
  for (int i = 0; i < vessels; ++i) {
    planning::MovingObstacle o;
    const double cn = 100 + 1000 * u(rng), ce = -250 + 500 * u(rng);
    const double dir = 6.283185307179586 * u(rng), speed = 0.3 + 1.2 * u(rng);
    const double c = std::cos(dir), s = std::sin(dir);
    std::vector<std::array<double, 2>> ring;
    for (const auto& [a, b] : {std::pair{-10.0, -4.0}, {10.0, -4.0}, {10.0, 4.0}, {-10.0, 4.0}})
      ring.push_back({cn + a * c - b * s, ce + a * s + b * c});
    o.shape = geometry::make_polygon(ring);
    o.velocity_mps = {speed * c, speed * s};
    o.velocity_sigma_mps = 0.05;
    out.push_back(std::move(o));
  }
  return out;
}

template <class Run>
void bench(benchmark::State& state, Run run, int vessels = 0) {
  const Map& m = map_for(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> y(-250, 250);
  std::vector<double> times;
  double cost = 0;
  for (auto _ : state) {
    planning::Problem pr;
    pr.cb = m.cb;
    if (vessels > 0) {
      pr.clearance_m = 10;
      pr.moving = draw_vessels(rng, vessels);
    }
    pr.start = {0, y(rng)};
    pr.goal = {1200, y(rng)};
    pr.c_v_mps = 0.5144;
    pr.psi_c_rad = 3.14159265358979;
    const auto t0 = Clock::now();
    cost += run(pr);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  test::add_percentiles(state, times);
  state.counters["cb_vertices"] = static_cast<double>(m.vertices);
  state.counters["mean_cost_s"] = cost / static_cast<double>(times.size());
}

void BM_TautPlan(benchmark::State& state) {
  planning::Planner planner;
  bench(state, [&](const planning::Problem& pr) {
    planner.reset();  // unrelated starts: no hysteresis between them
    return planner.plan(pr).cost_s;
  });
}
BENCHMARK(BM_TautPlan)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);

// The same cycles with 20 vessels among the static C-obstacles.
void BM_TautPlanWith20Vessels(benchmark::State& state) {
  planning::Planner planner;
  bench(
      state,
      [&](const planning::Problem& pr) {
        planner.reset();
        const planning::Plan p = planner.plan(pr);
        return p.segments.empty() ? 0.0 : p.cost_s;
      },
      20);
}
BENCHMARK(BM_TautPlanWith20Vessels)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(50);

void BM_NaiveVisibilityGraphDijkstra(benchmark::State& state) {
  bench(state, [](const planning::Problem& pr) { return test::naive_dijkstra(pr).cost_s; });
}
// O(n^3): 10,000 vertices would take hours, so the baseline stops at 1,000.
BENCHMARK(BM_NaiveVisibilityGraphDijkstra)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

// Travelling-time ratio Taut / optimal (the baseline is exact over the full graph), on the
// same problems.
void BM_CostRatioAgainstFullGraph(benchmark::State& state) {
  const Map& m = map_for(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> y(-250, 250);
  planning::Planner planner;
  double worst = 0, sum = 0;
  int n = 0;
  for (auto _ : state) {
    planning::Problem pr;
    pr.cb = m.cb;
    pr.start = {0, y(rng)};
    pr.goal = {1200, y(rng)};
    pr.c_v_mps = 0.5144;
    pr.psi_c_rad = 3.14159265358979;
    planner.reset();
    const double r = planner.plan(pr).cost_s / test::naive_dijkstra(pr).cost_s;
    worst = std::max(worst, r);
    sum += r;
    ++n;
  }
  state.counters["mean_ratio"] = sum / n;
  state.counters["max_ratio"] = worst;
}
BENCHMARK(BM_CostRatioAgainstFullGraph)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5);

}  // namespace

BENCHMARK_MAIN();

// Perf tier: one replanning cycle (Planner::plan: the graph, three A* searches for the ties)
// against C-obstacle vertex count, 100 / 1,000 / 10,000, on seeded random fields, with the
// textbook baseline (full visibility graph + Dijkstra) on the same maps side by side.
// Each iteration plans from a different start; p50/p99/max are reported as counters.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <random>

#include "common/geometry/geometry.hpp"
#include "common/planning/planner.hpp"

namespace {
using namespace taut;
using Clock = std::chrono::steady_clock;

// Obstacles on a jittered grid over 1200 x 600 m, grown by 5 m with `ppc` points per circle.
geometry::MultiPolygon field(int count, int ppc, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> j(-15, 15), r(8, 20), u(0.4, 1.0);
  std::vector<geometry::Polygon> shapes;
  const int cols = std::max(1, static_cast<int>(std::sqrt(count * 2.0)));
  for (int i = 0; i < count; ++i) {
    const double cx = 100 + (i % cols) * (1000.0 / cols) + j(rng);
    const double cy = -280 + (i / cols) * (560.0 / std::max(1, (count + cols - 1) / cols)) + j(rng);
    std::vector<std::array<double, 2>> pts;
    const double rr = r(rng);
    for (int k = 0; k < 6; ++k) {
      const double a = 2 * 3.14159265358979 * k / 6;
      pts.push_back({cx + rr * u(rng) * std::cos(a), cy + rr * u(rng) * std::sin(a)});
    }
    shapes.push_back(geometry::make_polygon(pts));
  }
  geometry::GrowOptions o;
  o.points_per_circle = ppc;
  return geometry::grow(geometry::unite(shapes), 5.0, o);
}

struct Map {
  geometry::MultiPolygon cb;
  std::size_t vertices;
};

const Map& map_for(int target) {
  static std::map<int, Map> cache;
  auto it = cache.find(target);
  if (it != cache.end()) return it->second;
  // Obstacle count and points per circle that land near the target vertex count.
  const int count = target <= 100 ? 6 : (target <= 1000 ? 40 : 120);
  int ppc = 8;
  geometry::MultiPolygon cb;
  for (; ppc <= 1024; ppc += 4) {
    cb = field(count, ppc, 11);
    if (geometry::vertex_count(cb) >= static_cast<std::size_t>(target)) break;
  }
  return cache[target] = {cb, geometry::vertex_count(cb)};
}

void percentiles(benchmark::State& state, std::vector<double> t) {
  std::sort(t.begin(), t.end());
  auto q = [&](double p) { return t[static_cast<std::size_t>(p * static_cast<double>(t.size() - 1))]; };
  state.counters["p50_ms"] = q(0.5) * 1e3;
  state.counters["p99_ms"] = q(0.99) * 1e3;
  state.counters["max_ms"] = t.back() * 1e3;
}

template <class Run>
void bench(benchmark::State& state, Run run) {
  const Map& m = map_for(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> y(-250, 250);
  std::vector<double> times;
  double cost = 0;
  for (auto _ : state) {
    planning::Problem pr;
    pr.cb = m.cb;
    pr.start = {0, y(rng)};
    pr.goal = {1200, y(rng)};
    pr.c_v_mps = 0.5144;
    pr.psi_c_rad = 3.14159265358979;
    const auto t0 = Clock::now();
    cost += run(pr);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
  }
  percentiles(state, times);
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
BENCHMARK(BM_TautPlan)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Iterations(50);

void BM_NaiveVisibilityGraphDijkstra(benchmark::State& state) {
  bench(state, [](const planning::Problem& pr) { return planning::naive_dijkstra(pr).cost_s; });
}
// O(n^3): 10,000 vertices would take hours, so the baseline stops at 1,000.
BENCHMARK(BM_NaiveVisibilityGraphDijkstra)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(5);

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
    const double r = planner.plan(pr).cost_s / planning::naive_dijkstra(pr).cost_s;
    worst = std::max(worst, r);
    sum += r;
    ++n;
  }
  state.counters["mean_ratio"] = sum / n;
  state.counters["max_ratio"] = worst;
}
BENCHMARK(BM_CostRatioAgainstFullGraph)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace

BENCHMARK_MAIN();

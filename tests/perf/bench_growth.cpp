// Perf tier: growth by d_c. The whole map at once (geometry::grow of 600 and 1,200 obstacles,
// united), and the modeller's incremental path (issue 16's budget: <= 5 ms per changed
// obstacle in a map of 1,000): CObstacleBuilder on 1,000 obstacles, one of them moved by
// 0.3 m per iteration. Obstacles: squares and hexagons of 3-8 m over 12 m x N by 300 m, the
// density of the modeller's benchmark field, grown by 5 m.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <random>

#include "common/geometry/geometry.hpp"
#include "tests/support/bench_counters.hpp"
#include "tests/support/obstacle_field.hpp"
#if __has_include("common/mapping/c_obstacles.hpp")
#include "common/mapping/c_obstacles.hpp"
#define TAUT_HAVE_C_OBSTACLE_BUILDER 1
#endif

namespace {
using namespace taut;
using Clock = std::chrono::steady_clock;

std::vector<geometry::Polygon> field(int count) {
  return test::obstacle_field(static_cast<std::size_t>(count), 0, 12.0 * count,
                              static_cast<unsigned>(9 + count), false);
}

void BM_GrowWholeMap(benchmark::State& state) {
  const auto shapes = field(static_cast<int>(state.range(0)));
  const geometry::MultiPolygon united = geometry::unite(shapes);
  std::vector<double> times;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const auto g = geometry::grow(united, 5.0);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    vertices = geometry::vertex_count(g);
  }
  test::add_percentiles(state, times);
  state.counters["c_obstacle_vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_GrowWholeMap)->Arg(600)->Arg(1200)->Unit(benchmark::kMillisecond)->Iterations(5);

#ifdef TAUT_HAVE_C_OBSTACLE_BUILDER
void BM_RegrowOneObstacle(benchmark::State& state) {
  auto shapes = field(static_cast<int>(state.range(0)));
  mapping::CObstacleBuilder builder(5.0, 16);
  auto inputs = [&] {
    std::vector<mapping::CObstacleBuilder::Input> in;
    for (std::size_t i = 0; i < shapes.size(); ++i)
      in.push_back({static_cast<std::uint32_t>(i + 1), &shapes[i], 0.0});
    return in;
  };
  builder.build(inputs());
  std::mt19937_64 rng(3);
  std::vector<double> times;
  std::size_t c_obstacles = 0, regrown = 0, united = 0;
  for (auto _ : state) {
    auto& s = shapes[rng() % shapes.size()];
    geometry::Polygon moved;
    boost::geometry::transform(
        s, moved,
        boost::geometry::strategy::transform::translate_transformer<double, 2, 2>(0.3, 0));
    s = moved;
    const auto in = inputs();
    const auto t0 = Clock::now();
    const auto out = builder.build(in);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    c_obstacles = out.size();
    regrown += builder.stats().regrown;
    united += builder.stats().united;
  }
  test::add_percentiles(state, times);
  state.counters["c_obstacles"] = static_cast<double>(c_obstacles);
  state.counters["regrown_per_build"] =
      static_cast<double>(regrown) / static_cast<double>(times.size());
  state.counters["united_per_build"] =
      static_cast<double>(united) / static_cast<double>(times.size());
}
BENCHMARK(BM_RegrowOneObstacle)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(200);
#endif

}  // namespace

BENCHMARK_MAIN();

// Perf tier: the sonar emulator per 256 x 500 frame (budget 2 ms) and the modeller per frame
// on maps of 50, 200 and 500 obstacles (budget p99 3 ms). Each iteration is one frame; the
// p50/p99/max of the per-frame times are reported as counters. Reports only.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "tests/support/bench_counters.hpp"
#include "tests/support/obstacle_field.hpp"
#include "tests/support/sonar_sim.hpp"

namespace {
using namespace taut;
using Clock = std::chrono::steady_clock;

// 60 obstacles (squares and hexagons, 6-16 m) scattered over 600 x 300 m, seeded.
std::vector<geometry::Polygon> field() { return test::obstacle_field(60, 20, 620, 5, true); }

void BM_SonarPing256x500(benchmark::State& state) {
  const sonar::World world(field());
  sonar::Emulator emu(sonar::SonarParams{});
  std::vector<double> times;
  double x = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    auto f = emu.ping({x, 0, 0}, x, world);
    benchmark::DoNotOptimize(f.intensity.data());
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    x = x > 600 ? 0 : x + 0.1;
  }
  test::add_percentiles(state, times);
}
BENCHMARK(BM_SonarPing256x500)->Unit(benchmark::kMillisecond);

// The modeller's frame time against the size of the map it holds (issue 16's budget: p99
// <= 3 ms at 50, 200 and 500 obstacles). The field of `field_of(n)`, lawnmower lanes at
// y = -70, 0, 70 flown 2 m per frame (untimed) until the map holds n obstacles, then 600
// frames at the survey's 0.1 m per frame, timed.
// The density of field() (60 in 600 x 300 m), plus a half.
std::vector<geometry::Polygon> field_of(int count) {
  return test::obstacle_field(static_cast<std::size_t>(count * 3 / 2), 20, 20 + 12.0 * count,
                              static_cast<unsigned>(5 + count), true);
}

void BM_ModellerFrame(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const auto shapes = field_of(count);
  const double length = 12.0 * count + 40;
  const sonar::World world(shapes);
  sonar::SonarParams sp;
  sonar::Emulator emu(sp);
  mapping::Modeller modeller(mapping::ModellerParams{});
  // Position s along the lawnmower (three lanes, alternating direction).
  auto pose_at = [&](double s) {
    const int lane = static_cast<int>(s / length) % 3;
    const double along = std::fmod(s, length);
    const bool north = lane != 1;
    return sonar::Pose{north ? along : length - along, -70.0 + 70.0 * lane,
                       north ? 0.0 : 3.14159265};
  };
  double s = 0, t = 0;
  auto frame = [&](double step, std::vector<double>* times) {
    const auto p = pose_at(s);
    const auto f = emu.ping(p, t, world);
    const auto scan = test::scan_of(f, sp);
    const auto t0 = Clock::now();
    modeller.update(scan, {p.x_m, p.y_m, p.psi_rad}, t);
    if (times) times->push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    s += step;
    t += 1.0 / 15.0;
  };
  while (modeller.map().obstacles.size() < static_cast<std::size_t>(count) && s < 3 * length)
    frame(2.0, nullptr);
  std::vector<double> times;
  for (auto _ : state) frame(0.1, &times);
  test::add_percentiles(state, times);
  state.counters["obstacles"] = static_cast<double>(modeller.map().obstacles.size());
  state.counters["c_obstacles"] = static_cast<double>(modeller.map().c_obstacles.size());
}
BENCHMARK(BM_ModellerFrame)
    ->Arg(50)
    ->Arg(200)
    ->Arg(500)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(600);

}  // namespace

BENCHMARK_MAIN();

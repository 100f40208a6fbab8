// Perf tier: the sonar emulator per 256 x 500 frame (budget 2 ms) and the modeller per frame
// on a map of at least 50 obstacles (budget p99 5 ms). Each iteration is one frame; the
// p50/p99/max of the per-frame times are reported as counters. Reports only.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "tests/support/bench_counters.hpp"
#include "tests/support/sonar_sim.hpp"

namespace {
using namespace taut;
using Clock = std::chrono::steady_clock;

// 60 obstacles (squares and hexagons, 6-16 m) scattered over 600 x 300 m, seeded.
std::vector<geometry::Polygon> field() {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(20, 620), uy(-150, 150), us(3, 8), ua(0, 3.14);
  std::vector<geometry::Polygon> out;
  while (out.size() < 60) {
    const double cx = ux(rng), cy = uy(rng), r = us(rng), a0 = ua(rng);
    if (std::abs(cy) < 12) continue;  // keep the survey lanes free
    if (std::abs(cy - 70) < 12 || std::abs(cy + 70) < 12) continue;
    std::vector<std::array<double, 2>> pts;
    const int n = out.size() % 2 ? 6 : 4;
    for (int k = 0; k < n; ++k) {
      const double a = a0 + 2 * 3.14159265 * k / n;
      pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
    }
    out.push_back(geometry::make_polygon(pts));
  }
  return out;
}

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

void BM_ModellerFrameWith50Obstacles(benchmark::State& state) {
  const auto shapes = field();
  const sonar::World world(shapes);
  sonar::SonarParams sp;
  sonar::Emulator emu(sp);
  mapping::Modeller modeller(mapping::ModellerParams{});
  // Lawnmower lanes at y = -70, 0, 70; untimed until the map holds 50 obstacles.
  std::vector<std::pair<sonar::Pose, double>> poses;
  for (double y : {-70.0, 0.0, 70.0}) {
    const bool north = y != 0.0;
    for (double s = 0; s < 640; s += 0.1)
      poses.push_back({{north ? s : 640 - s, y, north ? 0.0 : 3.14159265}, 0});
  }
  std::size_t i = 0;
  double t = 0;
  auto step = [&] {
    const auto& p = poses[i++ % poses.size()].first;
    const auto f = emu.ping(p, t, world);
    modeller.update(test::scan_of(f, sp), {p.x_m, p.y_m, p.psi_rad}, t);
    t += 1.0 / 15.0;
    return f;
  };
  while (modeller.map().obstacles.size() < 50 && i < poses.size()) step();
  std::vector<double> times;
  for (auto _ : state) {
    const auto& p = poses[i++ % poses.size()].first;
    state.PauseTiming();
    const auto f = emu.ping(p, t, world);
    const auto scan = test::scan_of(f, sp);
    state.ResumeTiming();
    const auto t0 = Clock::now();
    modeller.update(scan, {p.x_m, p.y_m, p.psi_rad}, t);
    times.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    t += 1.0 / 15.0;
  }
  test::add_percentiles(state, times);
  state.counters["obstacles"] = static_cast<double>(modeller.map().obstacles.size());
  state.counters["c_obstacles"] = static_cast<double>(modeller.map().c_obstacles.size());
}
BENCHMARK(BM_ModellerFrameWith50Obstacles)->Unit(benchmark::kMillisecond)->Iterations(600);

}  // namespace

BENCHMARK_MAIN();

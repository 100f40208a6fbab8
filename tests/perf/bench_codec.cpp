// Perf tier: the per-sample costs every reader and writer pays (CDR, validation, JSON),
// on the largest sample, a 256 x 500 sonar image. Reports only; nothing here judges.
#include <benchmark/benchmark.h>

#include "common/dds/cdr.hpp"
#include "common/dds/checked_type.hpp"
#include "common/dds/msg_codec.hpp"

namespace {
using namespace taut;

msg::SonarImage sonar_frame() {
  msg::SonarImage s;
  s.beam_count(256);
  s.bin_count(500);
  s.beam_angles_rad().resize(256, 0.1f);
  s.intensity().resize(256 * 500, 17);
  return s;
}

msg::ObstacleMap obstacle_map() {
  msg::ObstacleMap m;
  for (int i = 0; i < 50; ++i) {
    msg::CObstacle c;
    c.shape().outer().points().resize(64);
    m.c_obstacles().push_back(c);
  }
  return m;
}

void BM_SonarSerialize(benchmark::State& state) {
  auto s = sonar_frame();
  dds::CheckedType<msg::SonarImage> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&s)());
  for (auto _ : state) {
    payload.length = 0;
    benchmark::DoNotOptimize(type.serialize(&s, &payload));
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * payload.length);
}
BENCHMARK(BM_SonarSerialize);

void BM_SonarDeserialize(benchmark::State& state) {
  auto s = sonar_frame();
  dds::CheckedType<msg::SonarImage> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&s)());
  type.serialize(&s, &payload);
  msg::SonarImage out;
  for (auto _ : state) benchmark::DoNotOptimize(type.deserialize(&payload, &out));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * payload.length);
}
BENCHMARK(BM_SonarDeserialize);

void BM_SonarValidate(benchmark::State& state) {
  const auto s = sonar_frame();
  for (auto _ : state) benchmark::DoNotOptimize(dds::validate_sample(s));
}
BENCHMARK(BM_SonarValidate);

void BM_ObstacleMapValidate(benchmark::State& state) {
  const auto m = obstacle_map();
  for (auto _ : state) benchmark::DoNotOptimize(dds::validate_sample(m));
}
BENCHMARK(BM_ObstacleMapValidate);

// What the recorder pays per sample: the sample back to its CDR bytes.
void BM_SonarToCdr(benchmark::State& state) {
  const auto s = sonar_frame();
  for (auto _ : state) benchmark::DoNotOptimize(dds::to_cdr(s));
}
BENCHMARK(BM_SonarToCdr);

void BM_ObstacleMapToCdr(benchmark::State& state) {
  const auto m = obstacle_map();
  for (auto _ : state) benchmark::DoNotOptimize(dds::to_cdr(m));
}
BENCHMARK(BM_ObstacleMapToCdr);

void BM_VehicleStateToCdr(benchmark::State& state) {
  const auto v = dds::filled_sample<msg::VehicleState>(1);
  for (auto _ : state) benchmark::DoNotOptimize(dds::to_cdr(v));
}
BENCHMARK(BM_VehicleStateToCdr);

void BM_HealthJson(benchmark::State& state) {
  auto h = dds::filled_sample<msg::Health>(1);
  h.topics().resize(8);
  for (auto _ : state) benchmark::DoNotOptimize(dds::to_json(h));
}
BENCHMARK(BM_HealthJson);

}  // namespace

BENCHMARK_MAIN();

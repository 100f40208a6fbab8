// taut-test-peer: the other process of the component tests. It publishes on a test domain
// in one of several ways and runs until SIGINT or SIGTERM (or SIGKILL, on purpose).
//   publish-all --seed S --rate HZ [--sonar-bins N]   every type on its topic, filled from the
//                                             seed (sonar images of N bins a beam: large ones)
//   stream --topic T --rate HZ [--stall-after N]   stamped samples; stop writing after N
//   garbage --rate HZ                         malformed payloads and invalid samples on
//                                             taut/vehicle_state and taut/sonar_image,
//                                             interleaved with valid ones
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <thread>

#include "common/dds/msg_codec.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/writer.hpp"
#include "common/runtime/main.hpp"
#include "common/runtime/signals.hpp"
#include "common/util/args.hpp"

namespace taut {
namespace {

class Pacer {
 public:
  explicit Pacer(double rate_hz)
      : period_(std::chrono::nanoseconds(static_cast<long long>(1e9 / rate_hz))),
        next_(std::chrono::steady_clock::now()) {}
  bool next() {
    next_ += period_;
    std::this_thread::sleep_until(next_);
    return !runtime::StopSignal::requested();
  }

 private:
  std::chrono::nanoseconds period_;
  std::chrono::steady_clock::time_point next_;
};

int publish_all(dds::Participant& p, std::uint64_t seed, double rate, long sonar_bins) {
  dds::Writer<msg::VehicleState> w1(p, dds::topics::kVehicleState);
  dds::Writer<msg::SonarImage> w2(p, dds::topics::kSonarImage);
  dds::Writer<msg::ObstacleMap> w3(p, dds::topics::kObstacleMap);
  dds::Writer<msg::PlannedPath> w4(p, dds::topics::kPlannedPath);
  dds::Writer<msg::ActuatorCommand> w5(p, dds::topics::kActuatorCommand);
  dds::Writer<msg::MissionGoal> w6(p, dds::topics::kMissionGoal);
  dds::Writer<msg::Health> w7(p, dds::topics::kHealth);
  dds::Writer<msg::Contact> w8(p, dds::topics::kContacts);
  auto s1 = dds::filled_sample<msg::VehicleState>(seed);
  auto s2 = dds::filled_sample<msg::SonarImage>(seed);
  if (sonar_bins > 0) {
    s2.bin_count(static_cast<std::uint32_t>(sonar_bins));
    s2.intensity().resize(static_cast<std::size_t>(s2.beam_count()) * s2.bin_count(), 7);
  }
  auto s3 = dds::filled_sample<msg::ObstacleMap>(seed);
  auto s4 = dds::filled_sample<msg::PlannedPath>(seed);
  auto s5 = dds::filled_sample<msg::ActuatorCommand>(seed);
  auto s6 = dds::filled_sample<msg::MissionGoal>(seed);
  auto s7 = dds::filled_sample<msg::Health>(seed);
  auto s8 = dds::filled_sample<msg::Contact>(seed);
  std::printf("publishing\n");
  std::fflush(stdout);
  Pacer pacer(rate);
  do {
    w1.write_as_is(s1, 0);
    w2.write_as_is(s2, 0);
    w3.write_as_is(s3, 0);
    w4.write_as_is(s4, 0);
    w5.write_as_is(s5, 0);
    w6.write_as_is(s6, 0);
    w7.write_as_is(s7, 0);
    w8.write_as_is(s8, 0);
  } while (pacer.next());
  return 0;
}

int stream(dds::Participant& p, const std::string& topic, double rate, long stall_after) {
  const dds::TopicSpec* spec = dds::find_topic(topic);
  if (!spec) {
    std::fprintf(stderr, "unknown topic %s\n", topic.c_str());
    return 2;
  }
  int rc = 0;
  dds::dispatch_type(spec->type_name, [&]<class T>(std::type_identity<T>) {
    dds::Writer<T> w(p, *spec);
    T sample = dds::filled_sample<T>(1);
    Pacer pacer(rate);
    long n = 0;
    do {
      if (stall_after >= 0 && n == stall_after) {
        std::printf("stalled after %ld\n", n);
        std::fflush(stdout);
      }
      if (stall_after < 0 || n < stall_after) {
        const double now =
            std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        w.write(sample, now, now, now);
      }
      ++n;
    } while (pacer.next());
  });
  return rc;
}

int garbage(const dds::ParticipantOptions& base, double rate) {
  // The raw writers need a participant of their own: one type name, one type per participant.
  dds::ParticipantOptions raw_opts = base;
  raw_opts.name = "taut-test-peer-raw";
  dds::Participant raw(raw_opts);
  dds::Participant good(base);
  namespace fdds = eprosima::fastdds::dds;
  auto make_raw = [&](const dds::TopicSpec& spec) {
    // Arbitrary bytes under a Taut type name: what a buggy or hostile peer could send.
    fdds::TypeSupport type(new dds::RawType(spec.type_name, 1 << 16));
    fdds::Topic* t = raw.topic(spec, type);
    return raw.publisher()->create_datawriter(t, raw.writer_qos(spec));
  };
  fdds::DataWriter* raw_state = make_raw(dds::topics::kVehicleState);
  fdds::DataWriter* raw_sonar = make_raw(dds::topics::kSonarImage);
  dds::Writer<msg::VehicleState> state(good, dds::topics::kVehicleState);

  // Too short for a VehicleState: encapsulation header and 6 bytes.
  dds::RawSample truncated{{0x00, 0x01, 0x00, 0x00, 1, 2, 3, 4, 5, 6}, {}};
  // A SonarImage whose sequence claims 4 billion floats.
  dds::RawSample huge{{0x00, 0x01, 0x00, 0x00}, {}};
  huge.cdr.resize(4 + 32 + 8 + 4 + 4, 0);  // encapsulation, header, ping stamp, beam and bin counts
  for (int i = 0; i < 4; ++i) huge.cdr.push_back(0xFF);  // beam_angles_rad length: 2^32 - 1
  msg::VehicleState nan_state = dds::filled_sample<msg::VehicleState>(3);
  nan_state.nav().x_m(std::numeric_limits<double>::quiet_NaN());
  msg::VehicleState valid = dds::filled_sample<msg::VehicleState>(4);
  std::printf("sending\n");
  std::fflush(stdout);
  Pacer pacer(rate);
  do {
    raw_state->write(&truncated);
    raw_sonar->write(&huge);
    state.write(nan_state, 1.0, 1.0, 1.0);
    state.write(valid, 2.0, 2.0, 2.0);
  } while (pacer.next());
  raw.publisher()->delete_datawriter(raw_state);
  raw.publisher()->delete_datawriter(raw_sonar);
  return 0;
}

}  // namespace
}  // namespace taut

int main(int argc, char** argv) {
  using namespace taut;
  runtime::StopSignal::install();
  util::Args a;
  a.positional("MODE", "publish-all, stream or garbage")
      .option("seed", "S", "sample seed", "1")
      .option("rate", "HZ", "write rate", "20")
      .option("topic", "T", "topic for stream", "taut/vehicle_state")
      .option("stall-after", "N", "stream: stop writing after N samples (-1: never)", "-1")
      .option("sonar-bins", "N", "publish-all: range bins a beam of the sonar images (0: filled)",
              "0");
  runtime::add_runtime_options(a);
  try {
    a.parse(argc, argv);
    auto o = runtime::runtime_options(a);
    o.participant.name = "taut-test-peer";
    const std::string mode = a.positionals().at(0);
    if (mode == "garbage") return garbage(o.participant, a.get_double("rate"));
    taut::dds::Participant p(o.participant);
    if (mode == "publish-all") {
      return publish_all(p, static_cast<std::uint64_t>(a.get_int("seed")), a.get_double("rate"),
                         a.get_int("sonar-bins"));
    }
    if (mode == "stream") {
      return stream(p, a.get("topic"), a.get_double("rate"), a.get_int("stall-after"));
    }
    std::fprintf(stderr, "unknown mode %s\n", mode.c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut-test-peer: %s\n", e.what());
    return 2;
  }
}

#pragma once
// A DDS domain participant built from the XML profile file (deploy/qos/taut_qos.xml), with
// one publisher and one subscriber, a topic cache, and topic QoS chosen by profile name and
// scaled to the time warp. Owns every entity it created; readers and writers made from it
// must be destroyed before it (components hold it first, endpoints after).

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <typeindex>
#include <vector>

#include "common/dds/endpoint.hpp"
#include "common/dds/topics.hpp"

namespace taut::dds {

namespace fdds = eprosima::fastdds::dds;

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// TAUT_NAMES: "ros2" for ROS 2's names, else (unset, "taut") Taut's. Other values are refused
// where the option is parsed (runtime::runtime_options).
WireNames default_wire_names();

struct ParticipantOptions {
  int domain_id = 0;                                    // 0..232
  std::string qos_file;                                 // empty: default_qos_file()
  std::string profile = "taut.participant";             // participant profile in the XML file
  std::string name = "taut";                            // participant name seen by others
  double warp = 1.0;                                    // deadlines and leases are divided by it
  fdds::DomainParticipantListener* listener = nullptr;  // discovery events (tools)
  // DDS Security: a directory made by `taut security init` (empty: no security) and the role
  // whose identity this participant takes from it (common/security/security.hpp).
  std::string security_dir;
  std::string security_role;
  // Topic and type names on the wire (topics.hpp): Taut's, or ROS 2's (env TAUT_NAMES=ros2).
  WireNames names = default_wire_names();
};

// TAUT_SECURITY_DIR, or empty.
std::string default_security_dir();

// TAUT_QOS_FILE if set, else qos/taut_qos.xml in util::data_dir() (share/taut beside this
// executable's bin/). Throws DdsError when none exists.
std::string default_qos_file();

// Loads an XML profile file once per process; throws DdsError naming the file on failure.
void load_qos_file(const std::string& path);

// What Taut takes from a QoS file and the file does not have: the participant profile
// `participant` and each Taut topic's data_writer and data_reader profile. Empty: all there.
struct MissingProfile {
  bool participant = false;  // the participant profile (else a topic's)
  std::string what;  // e.g. "participant profile 'no.such'", "data_writer profile 'taut.health'"
};
std::vector<MissingProfile> missing_profiles(const std::string& qos_file,
                                             const std::string& participant);

// A QoS duration in seconds; 0 for an infinite one (no deadline).
double seconds_or_zero(const eprosima::fastrtps::Duration_t& d);

// The highest warp a QoS file allows: every deadline, liveliness lease and announcement period
// of the Taut topics' profiles, divided by the warp, must stay at or above kMinScaledS (Fast DDS
// 2.9 runs its timers in whole milliseconds). `limited_by` names the shortest of them.
inline constexpr double kMinScaledS = 0.005;
// Whether `duration_s` at `warp` stays at or above kMinScaledS (to rounding: 75 ms at warp 15
// is 5 ms).
inline bool warp_allows(double duration_s, double warp) {
  return duration_s / warp >= kMinScaledS * (1.0 - 1e-9);
}
struct WarpLimit {
  double max_warp = 0;
  std::string limited_by;  // e.g. "data_writer profile 'taut.vehicle_state': deadline 0.075 s"
};
WarpLimit warp_limit(const std::string& qos_file);

class Participant {
 public:
  explicit Participant(ParticipantOptions options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  fdds::DomainParticipant* raw() const { return participant_; }
  fdds::Publisher* publisher() const { return publisher_; }
  fdds::Subscriber* subscriber() const { return subscriber_; }
  const ParticipantOptions& options() const { return options_; }
  // For an entity DDS refused: with security, which permissions may have refused it
  // (" (DDS Security: ...)"); else empty.
  std::string refusal_hint() const;

  // The topic for a spec, created on first use; checks that the type matches the spec.
  fdds::Topic* topic(const TopicSpec& spec, fdds::TypeSupport type);

  // QoS of the spec's profile, deadlines and liveliness leases divided by the warp.
  fdds::DataWriterQos writer_qos(const TopicSpec& spec) const;
  fdds::DataReaderQos reader_qos(const TopicSpec& spec) const;

  // Counters of every endpoint made from this participant, for Health.
  std::shared_ptr<EndpointCounters> add_endpoint(const TopicSpec& spec, bool is_writer);
  // (Health takes each one's recent late gaps, so they are not const.)
  std::vector<std::shared_ptr<EndpointCounters>> endpoints() const;

 private:
  ParticipantOptions options_;
  // The participant profile's `taut.heartbeat_period_s` property: every writer's heartbeat
  // period (sim seconds at warp 1) instead of its profile's (deploy/qos/taut_qos.xml says why).
  std::optional<double> heartbeat_period_s_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  struct TopicEntry {
    fdds::Topic* topic;
    std::type_index support;  // decoded (the generated type) or pass-through (RawType)
  };
  std::map<std::string, TopicEntry, std::less<>> topics_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<EndpointCounters>> endpoints_;
};

}  // namespace taut::dds

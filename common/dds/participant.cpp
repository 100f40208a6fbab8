#include "common/dds/participant.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <unistd.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>

#include "common/security/security.hpp"
#include "common/util/data_path.hpp"

namespace taut::dds {

namespace {
using eprosima::fastrtps::Duration_t;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

// Fast DDS 2.9 runs deadline and lease timers in whole milliseconds: below a few ms a scaled
// QoS turns into a storm of false misses, so refuse the warp instead (kMinScaledS).

Duration_t scaled(const Duration_t& d, double warp, const std::string& what) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return d;
  const long double s =
      static_cast<long double>(d.seconds) + static_cast<long double>(d.nanosec) * 1e-9L;
  const long double out = s / static_cast<long double>(warp);
  if (!warp_allows(static_cast<double>(s), warp) || out > 2.0e9L) {
    throw DdsError(what + " of " + std::to_string(static_cast<double>(s)) + " s at warp " +
                   std::to_string(warp) + " would be " + std::to_string(static_cast<double>(out)) +
                   " s, outside [0.005 s, 2e9 s]: use a smaller warp");
  }
  return Duration_t(out);
}

// A heartbeat period divided by the warp, but never below kMinScaledS: unlike a deadline, a
// heartbeat that comes a little late only slows a repair, so a high warp is not refused for it.
Duration_t scaled_heartbeat(const Duration_t& d, double warp) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return d;
  const double s = (static_cast<double>(d.seconds) + static_cast<double>(d.nanosec) * 1e-9) / warp;
  return Duration_t(std::max(s, kMinScaledS));
}

}  // namespace

double seconds_or_zero(const Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return 0.0;
  return static_cast<double>(d.seconds) + static_cast<double>(d.nanosec) * 1e-9;
}

std::string default_qos_file() {
  if (const char* env = std::getenv("TAUT_QOS_FILE"); env && *env) return env;
  // PREFIX/share/taut/qos beside the binary's bin/ (in a build tree, the checkout's deploy/).
  const std::string data = util::data_dir();
  const std::filesystem::path file = std::filesystem::path(data) / "qos" / "taut_qos.xml";
  if (!data.empty() && std::filesystem::exists(file)) return file.string();
  const std::filesystem::path expected = std::filesystem::path(util::exe_dir()).parent_path() /
                                         "share" / "taut" / "qos" / "taut_qos.xml";
  throw DdsError("no QoS profile file found: set TAUT_QOS_FILE or pass --qos FILE (looked for " +
                 expected.lexically_normal().string() + ")");
}

void load_qos_file(const std::string& path) {
  static std::mutex m;
  static std::set<std::string> loaded;
  std::lock_guard lock(m);
  if (loaded.count(path)) return;
  if (!std::filesystem::exists(path)) throw DdsError(path + ": QoS profile file does not exist");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(path) != ReturnCode::RETCODE_OK) {
    throw DdsError(path + ": Fast DDS could not parse the QoS profile file");
  }
  loaded.insert(path);
}

std::vector<MissingProfile> missing_profiles(const std::string& qos_file,
                                             const std::string& participant) {
  namespace xml = eprosima::fastrtps::xmlparser;
  load_qos_file(qos_file);
  std::vector<MissingProfile> out;
  eprosima::fastrtps::ParticipantAttributes pa;
  if (xml::XMLProfileManager::fillParticipantAttributes(participant, pa, false) !=
      xml::XMLP_ret::XML_OK)
    out.push_back({true, "participant profile '" + participant + "'"});
  for (const auto& t : topics::kAll) {
    const std::string profile(t.qos_profile);
    eprosima::fastrtps::PublisherAttributes w;
    if (xml::XMLProfileManager::fillPublisherAttributes(profile, w, false) != xml::XMLP_ret::XML_OK)
      out.push_back({false, "data_writer profile '" + profile + "'"});
    eprosima::fastrtps::SubscriberAttributes r;
    if (xml::XMLProfileManager::fillSubscriberAttributes(profile, r, false) !=
        xml::XMLP_ret::XML_OK)
      out.push_back({false, "data_reader profile '" + profile + "'"});
  }
  return out;
}

WarpLimit warp_limit(const std::string& qos_file) {
  namespace xml = eprosima::fastrtps::xmlparser;
  load_qos_file(qos_file);
  WarpLimit out;
  out.max_warp = std::numeric_limits<double>::infinity();
  auto consider = [&](const Duration_t& d, const std::string& what) {
    const double s = seconds_or_zero(d);
    if (s <= 0) return;
    if (s / kMinScaledS < out.max_warp) {
      out.max_warp = s / kMinScaledS;
      char b[64];
      std::snprintf(b, sizeof b, " %g s", s);
      out.limited_by = what + b;
    }
  };
  for (const auto& t : topics::kAll) {
    const std::string profile(t.qos_profile);
    eprosima::fastrtps::PublisherAttributes w;
    if (xml::XMLProfileManager::fillPublisherAttributes(profile, w, false) ==
        xml::XMLP_ret::XML_OK) {
      const std::string name = "data_writer profile '" + profile + "': ";
      consider(w.qos.m_deadline.period, name + "deadline");
      consider(w.qos.m_liveliness.lease_duration, name + "liveliness lease");
      consider(w.qos.m_liveliness.announcement_period, name + "liveliness announcement");
    }
    eprosima::fastrtps::SubscriberAttributes r;
    if (xml::XMLProfileManager::fillSubscriberAttributes(profile, r, false) ==
        xml::XMLP_ret::XML_OK) {
      const std::string name = "data_reader profile '" + profile + "': ";
      consider(r.qos.m_deadline.period, name + "deadline");
      consider(r.qos.m_liveliness.lease_duration, name + "liveliness lease");
    }
  }
  return out;
}

namespace {
// Fault injection for the loss tests: TAUT_LOSS_PERCENT=N (1 to 99) replaces the profile's
// transports with Fast DDS's test UDPv4 transport, which drops N % of every RTPS message it
// sends (data, heartbeats, acknacks, gaps, discovery). Unset or 0: the profile as it is.
void apply_loss_injection(fdds::DomainParticipantQos& pqos, std::uint32_t domain_id) {
  const char* env = std::getenv("TAUT_LOSS_PERCENT");
  if (!env || !*env) return;
  int percent = -1;
  const std::string text(env);
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), percent);
  if (ec != std::errc() || end != text.data() + text.size() || percent < 0 || percent > 99) {
    throw DdsError("TAUT_LOSS_PERCENT: expected a whole percentage from 0 to 99, got '" + text +
                   "'");
  }
  if (percent == 0) return;
  auto lossy = std::make_shared<eprosima::fastdds::rtps::test_UDPv4TransportDescriptor>();
  std::uint32_t peers_range = lossy->maxInitialPeersRange;
  for (const auto& t : pqos.transport().user_transports) {
    if (const auto* udp =
            dynamic_cast<const eprosima::fastdds::rtps::UDPv4TransportDescriptor*>(t.get())) {
      lossy->sendBufferSize = udp->sendBufferSize;
      lossy->receiveBufferSize = udp->receiveBufferSize;
      lossy->interfaceWhiteList = udp->interfaceWhiteList;
      peers_range = udp->maxInitialPeersRange;
      break;
    }
  }
  // The test transport ignores its descriptor's maxInitialPeersRange and announces to
  // participant ids 0-3 only, so the fifth and later processes on a host never discovered
  // each other (the planner's ObstacleMap reader stayed unmatched). Name the profile's range
  // of peers with explicit metatraffic ports instead; those are used as given.
  const auto& port = pqos.wire_protocol().port;
  eprosima::fastrtps::rtps::LocatorList_t peers;
  for (const auto& peer : pqos.wire_protocol().builtin.initialPeersList) {
    if (peer.port != 0) {
      peers.push_back(peer);
      continue;
    }
    for (std::uint32_t id = 0; id < peers_range; ++id) {
      // PortParameters::getUnicastPort, which exits the process above port 65535.
      const std::uint32_t number = port.portBase + port.domainIDGain * domain_id + port.offsetd1 +
                                   port.participantIDGain * id;
      if (number > 65535) break;
      auto explicit_peer = peer;
      explicit_peer.port = number;
      peers.push_back(explicit_peer);
    }
  }
  pqos.wire_protocol().builtin.initialPeersList = peers;
  lossy->percentageOfMessagesToDrop = static_cast<std::uint8_t>(percent);
  pqos.transport().user_transports.clear();
  pqos.transport().user_transports.push_back(lossy);
  pqos.transport().use_builtin_transports = false;
}
// The builtin DDS Security plugins with the role's files from the security directory, checked
// first (common/security), so that a missing, expired or altered file is named and the process
// stops before it joins the domain; Fast DDS alone only fails to create the participant.
void apply_security(fdds::DomainParticipantQos& pqos, const ParticipantOptions& o) {
  if (o.security_dir.empty()) return;
  if (o.security_role.empty()) {
    throw DdsError("security directory " + o.security_dir + " given, but no role to take from it");
  }
  security::IdentityFiles files;
  try {
    files = security::check_identity(o.security_dir, o.security_role);
  } catch (const security::SecurityError& e) {
    throw DdsError("DDS Security (--security or TAUT_SECURITY_DIR: " + o.security_dir +
                   "): " + e.what());
  }
  auto uri = [](const std::string& path) {
    return "file://" + std::filesystem::absolute(path).lexically_normal().string();
  };
  auto& props = pqos.properties().properties();
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  for (const auto& [name, value] : std::vector<std::pair<std::string, std::string>>{
           {"dds.sec.auth.plugin", "builtin.PKI-DH"},
           {auth + "identity_ca", uri(files.ca_cert)},
           {auth + "identity_certificate", uri(files.cert)},
           {auth + "private_key", uri(files.key)},
           {"dds.sec.access.plugin", "builtin.Access-Permissions"},
           {access + "permissions_ca", uri(files.ca_cert)},
           {access + "governance", uri(files.governance)},
           {access + "permissions", uri(files.permissions)},
           {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
       }) {
    props.emplace_back(name, value);
  }
}
}  // namespace

std::string default_security_dir() {
  const char* env = std::getenv("TAUT_SECURITY_DIR");
  return env && *env ? env : "";
}

Participant::Participant(ParticipantOptions options) : options_(std::move(options)) {
  if (options_.domain_id < 0 || options_.domain_id > 232) {
    throw DdsError("domain id must be in [0, 232], got " + std::to_string(options_.domain_id));
  }
  if (options_.names == WireNames::kRos2 && !options_.security_dir.empty()) {
    // The permissions (taut security init) grant Taut's topic names, not ROS 2's.
    throw DdsError(
        "ROS 2 names (TAUT_NAMES=ros2, --names ros2) with DDS Security: the permissions of " +
        options_.security_dir +
        " name Taut's topics (taut/...), not rt/taut/...; use one or the other");
  }
  if (options_.qos_file.empty()) options_.qos_file = default_qos_file();
  load_qos_file(options_.qos_file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile(options_.profile, pqos) != ReturnCode::RETCODE_OK) {
    throw DdsError(options_.qos_file + ": no participant profile '" + options_.profile + "'");
  }
  pqos.name(options_.name);
  // The profile's own properties: the QoS from the factory starts from the default profile's,
  // so a property of taut.participant would apply to every profile.
  eprosima::fastrtps::ParticipantAttributes own;
  eprosima::fastrtps::xmlparser::XMLProfileManager::fillParticipantAttributes(options_.profile, own,
                                                                              false);
  for (const auto& property : own.rtps.properties.properties()) {
    if (property.name() != "taut.heartbeat_period_s") continue;
    double s = 0;
    const std::string& v = property.value();
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), s);
    if (v.empty() || ec != std::errc() || end != v.data() + v.size() || !(s > 0 && s <= 3600)) {
      throw DdsError(options_.qos_file + ": participant profile '" + options_.profile +
                     "': property taut.heartbeat_period_s: expected seconds in (0, 3600], got '" +
                     v + "'");
    }
    heartbeat_period_s_ = s;
  }
  apply_loss_injection(pqos, static_cast<std::uint32_t>(options_.domain_id));
  apply_security(pqos, options_);
  participant_ = factory->create_participant(
      static_cast<fdds::DomainId_t>(options_.domain_id), pqos, options_.listener,
      options_.listener ? fdds::StatusMask::none() : fdds::StatusMask::all());
  if (!participant_) {
    throw DdsError("could not create a DDS participant on domain " +
                   std::to_string(options_.domain_id) + " with profile '" + options_.profile + "'" +
                   (options_.security_dir.empty()
                        ? std::string()
                        : " and the identity '" + options_.security_role + "' of " +
                              options_.security_dir + " (Fast DDS's log above says why)"));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw DdsError("could not create a DDS publisher and subscriber");
  }
}

Participant::~Participant() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

WireNames default_wire_names() {
  const char* v = std::getenv("TAUT_NAMES");
  return v && std::string_view(v) == "ros2" ? WireNames::kRos2 : WireNames::kTaut;
}

fdds::Topic* Participant::topic(const TopicSpec& spec, fdds::TypeSupport type) {
  std::lock_guard lock(mutex_);
  const std::type_index support(typeid(*type.get()));
  if (auto it = topics_.find(spec.name); it != topics_.end()) {
    // One topic per name in a participant: its endpoints share one type support, so a
    // pass-through reader and a typed writer of one topic need two participants.
    if (it->second.support != support) {
      throw DdsError("topic " + std::string(spec.name) +
                     " is already used with another type support in this participant");
    }
    return it->second.topic;
  }
  if (type.get_type_name() != spec.type_name) {
    throw DdsError("topic " + std::string(spec.name) + " carries " + std::string(spec.type_name) +
                   ", not " + type.get_type_name());
  }
  const std::string wire_type = wire_type_name(spec.type_name, options_.names);
  if (type.register_type(participant_, wire_type) != ReturnCode::RETCODE_OK) {
    throw DdsError("could not register type " + wire_type);
  }
  fdds::Topic* t = participant_->create_topic(wire_topic_name(spec.name, options_.names), wire_type,
                                              fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("could not create topic " + std::string(spec.name) + refusal_hint());
  topics_.emplace(std::string(spec.name), TopicEntry{t, support});
  return t;
}

fdds::DataWriterQos Participant::writer_qos(const TopicSpec& spec) const {
  fdds::DataWriterQos q;
  if (publisher_->get_datawriter_qos_from_profile(std::string(spec.qos_profile), q) !=
      ReturnCode::RETCODE_OK) {
    throw DdsError(options_.qos_file + ": no data_writer profile '" +
                   std::string(spec.qos_profile) + "' for topic " + std::string(spec.name));
  }
  const std::string name = "data_writer profile '" + std::string(spec.qos_profile) + "': ";
  q.deadline().period = scaled(q.deadline().period, options_.warp, name + "deadline");
  q.liveliness().lease_duration =
      scaled(q.liveliness().lease_duration, options_.warp, name + "liveliness lease");
  q.liveliness().announcement_period =
      scaled(q.liveliness().announcement_period, options_.warp, name + "liveliness announcement");
  auto& times = q.reliable_writer_qos().times;
  if (heartbeat_period_s_) times.heartbeatPeriod = Duration_t(*heartbeat_period_s_);
  times.heartbeatPeriod = scaled_heartbeat(times.heartbeatPeriod, options_.warp);
  return q;
}

fdds::DataReaderQos Participant::reader_qos(const TopicSpec& spec) const {
  fdds::DataReaderQos q;
  if (subscriber_->get_datareader_qos_from_profile(std::string(spec.qos_profile), q) !=
      ReturnCode::RETCODE_OK) {
    throw DdsError(options_.qos_file + ": no data_reader profile '" +
                   std::string(spec.qos_profile) + "' for topic " + std::string(spec.name));
  }
  const std::string name = "data_reader profile '" + std::string(spec.qos_profile) + "': ";
  q.deadline().period = scaled(q.deadline().period, options_.warp, name + "deadline");
  q.liveliness().lease_duration =
      scaled(q.liveliness().lease_duration, options_.warp, name + "liveliness lease");
  return q;
}

std::string Participant::refusal_hint() const {
  if (options_.security_dir.empty()) return "";
  return " (DDS Security: probably not allowed by the permissions of '" + options_.security_role +
         "' in " +
         security::identity_files(options_.security_dir, options_.security_role).permissions +
         "; `taut security check " + options_.security_dir + "` prints who may do what)";
}

std::shared_ptr<EndpointCounters> Participant::add_endpoint(const TopicSpec& spec, bool is_writer) {
  std::lock_guard lock(mutex_);
  auto c = std::make_shared<EndpointCounters>(std::string(spec.name), is_writer);
  endpoints_.push_back(c);
  return c;
}

std::vector<std::shared_ptr<EndpointCounters>> Participant::endpoints() const {
  std::lock_guard lock(mutex_);
  return {endpoints_.begin(), endpoints_.end()};
}

}  // namespace taut::dds

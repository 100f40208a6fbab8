#pragma once
// Shared pieces of the monitoring commands: option parsing and a participant for tools.
#include <sys/wait.h>
#include <atomic>
#include <chrono>
#include <cmath>

#include <cstdio>
#include <ctime>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include "common/dds/participant.hpp"
#include "common/runtime/main.hpp"
#include "common/runtime/signals.hpp"
#include "common/util/args.hpp"
#include "common/util/text.hpp"

namespace taut::cli {

// Parses args; prints help or the error. Returns -1 to go on, else an exit code.
inline int parse_or_exit(util::Args& a, const std::vector<std::string>& args, const char* usage,
                         const char* what, bool dds_options = true) {
  a.flag("help", "show this help and exit");
  if (dds_options) runtime::add_runtime_options(a);
  try {
    a.parse(args);
  } catch (const util::ArgError& e) {
    if (std::find(args.begin(), args.end(), "--help") == args.end()) {
      std::fprintf(stderr, "%s: %s\n", usage, e.what());
      return 2;
    }
  }
  if (a.has("help") || std::find(args.begin(), args.end(), "--help") != args.end()) {
    std::printf("usage: %s\n%s\n\n%s", usage, what, a.help().c_str());
    return 0;
  }
  return -1;
}

// Parses "A,B" into two finite numbers; false for anything else ("1,b", "1", "1,2,3").
inline bool parse_pair(const std::string& text, double& a, double& b) {
  const auto parts = util::split(text, ',');
  if (parts.size() != 2) return false;
  try {
    std::size_t ua = 0, ub = 0;
    a = std::stod(parts[0], &ua);
    b = std::stod(parts[1], &ub);
    return ua == parts[0].size() && ub == parts[1].size() && std::isfinite(a) && std::isfinite(b);
  } catch (const std::exception&) {
    return false;
  }
}

// Raised by a reader's DDS listener, waited on by the tool's own thread, which then takes the
// samples: the listener never takes a lock or a sample itself.
class DataSignal {
 public:
  std::function<void()> callback() {
    return [this] {
      pending_ = true;
      runtime::StopSignal::notify();
    };
  }
  void clear() { pending_ = false; }
  void wait_until(std::chrono::system_clock::time_point deadline) {
    runtime::StopSignal::wait_until(deadline, [this] { return pending_.load(); });
  }
  void wait_for(std::chrono::milliseconds ms) { wait_until(std::chrono::system_clock::now() + ms); }

 private:
  std::atomic<bool> pending_{true};
};

// Local time as YYYYmmdd-HHMMSS, for run folder names.
inline std::string local_timestamp() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y%m%d-%H%M%S", std::localtime(&t));
  return b;
}

// A secure handshake that has not finished this long has stalled: a fresh one takes 0.2-1.3 s
// on one host or two (tests/perf/secure_join.sh). A tool then joins again as a new participant,
// at most this many times.
inline constexpr double kHandshakeStallS = 2.5;
inline constexpr int kMaxRejoins = 3;

// What a monitor saw of the others joining, by participant name: when each was discovered,
// authenticated (DDS Security) and when its writers were; so that a tool can say at which step
// something it waited for stopped, instead of only that it did not come.
class JoinLog : public dds::fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(
      dds::fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo::DISCOVERY_STATUS;
    std::lock_guard lock(mutex_);
    auto& p = by_prefix_[info.info.m_guid.guidPrefix];
    p.name = info.info.m_participantName.to_string();
    if (info.status == S::DISCOVERED_PARTICIPANT && p.discovered_s < 0) p.discovered_s = now_s();
    if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT) {
      p.left_s = now_s();
    }
  }
#if HAVE_SECURITY
  void onParticipantAuthentication(
      dds::fdds::DomainParticipant*,
      eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHENTICATION_STATUS;
    std::lock_guard lock(mutex_);
    auto& p = by_prefix_[info.guid.guidPrefix];
    if (info.status == S::AUTHORIZED_PARTICIPANT) {
      p.authenticated_s = now_s();
    } else {
      p.refused_s = now_s();
    }
  }
#endif
  void on_publisher_discovery(dds::fdds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    saw_writer(info.info);
  }
  // A writer discovered (for listeners that override on_publisher_discovery themselves).
  void saw_writer(const eprosima::fastrtps::rtps::WriterProxyData& w) {
    std::lock_guard lock(mutex_);
    by_prefix_[w.guid().guidPrefix].writers.emplace(w.topicName().to_string(), now_s());
  }
  // Before joining again as a new participant: what the old one saw no longer applies.
  void forget() {
    std::lock_guard lock(mutex_);
    by_prefix_.clear();
  }

  // The name of a participant discovered at least AFTER_S seconds ago whose authentication
  // neither succeeded nor failed (and which has not left), or "" if there is none. Under DDS
  // Security that is a stalled handshake: Fast DDS 2.9 now and then never completes one
  // between a new participant and one of those already there (docs/security.md, "Joining").
  std::string stalled(double after_s) const {
    std::lock_guard lock(mutex_);
    const double now = now_s();
    for (const auto& [prefix, p] : by_prefix_) {
      if (p.discovered_s >= 0 && now - p.discovered_s >= after_s && p.authenticated_s < 0 &&
          p.refused_s < 0 && p.left_s < 0) {
        return p.name.empty() ? "a participant" : p.name;
      }
    }
    return "";
  }

  // Where the participant NAME stands, for an error line: "never discovered", or the times
  // (seconds since this monitor started) of each step it made towards a writer of TOPIC.
  std::string explain(const std::string& name, const std::string& topic) const {
    std::lock_guard lock(mutex_);
    std::string out;
    for (const auto& [prefix, p] : by_prefix_) {
      if (p.name != name) continue;
      char b[160];
      std::snprintf(b, sizeof b, "%sparticipant discovered at %.2f s", out.empty() ? "" : "; ",
                    p.discovered_s);
      out += b;
      if (p.authenticated_s >= 0) {
        std::snprintf(b, sizeof b, ", authenticated at %.2f s", p.authenticated_s);
        out += b;
      }
      if (p.refused_s >= 0) {
        std::snprintf(b, sizeof b, ", refused authentication at %.2f s", p.refused_s);
        out += b;
      }
      const auto w = p.writers.find(topic);
      if (w != p.writers.end()) {
        std::snprintf(b, sizeof b, ", its %s writer discovered at %.2f s", topic.c_str(),
                      w->second);
      } else {
        std::snprintf(b, sizeof b, ", no %s writer discovered (%zu others)", topic.c_str(),
                      p.writers.size());
      }
      out += b;
      if (p.left_s >= 0) {
        std::snprintf(b, sizeof b, ", left at %.2f s", p.left_s);
        out += b;
      }
    }
    if (out.empty()) {
      std::size_t authenticated = 0;
      for (const auto& [prefix, p] : by_prefix_) authenticated += p.authenticated_s >= 0;
      char b[160];
      std::snprintf(b, sizeof b,
                    "no participant of that name discovered (%zu others seen, %zu authenticated)",
                    by_prefix_.size(), authenticated);
      out = b;
    }
    return out;
  }

 private:
  struct Remote {
    std::string name;
    double discovered_s = -1, authenticated_s = -1, refused_s = -1, left_s = -1;
    std::map<std::string, double> writers;  // topic -> first discovered
  };
  double now_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  mutable std::mutex mutex_;
  const std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, Remote> by_prefix_;
};

// When a tool joins again as a new participant: under DDS Security, once a handshake has
// stalled (JoinLog::stalled), at most kMaxRejoins times, each said on stderr (the line
// tests/perf/secure_join.sh counts).
class Rejoins {
 public:
  Rejoins(const char* tool, const util::Args& a)
      : tool_(tool), secure_(!runtime::runtime_options(a).participant.security_dir.empty()) {}
  // Whether to join again now, given what `joins` saw; says so and counts it when it is.
  bool due(const JoinLog& joins) {
    if (!secure_ || done_ >= kMaxRejoins) return false;
    const std::string who = joins.stalled(kHandshakeStallS);
    if (who.empty()) return false;
    std::fprintf(stderr,
                 "%s: the DDS Security handshake with %s has not finished in %g s; joining "
                 "again as a new participant\n",
                 tool_, who.c_str(), kHandshakeStallS);
    ++done_;
    return true;
  }

 private:
  const char* tool_;
  bool secure_;
  int done_ = 0;
};

inline std::unique_ptr<dds::Participant> tool_participant(
    const util::Args& a, const std::string& name,
    dds::fdds::DomainParticipantListener* listener = nullptr, const std::string& role = "monitor") {
  auto o = runtime::runtime_options(a);
  o.participant.name = name;
  o.participant.security_role = role;  // with --security: the identity taken from the directory
  o.participant.listener = listener;
  return std::make_unique<dds::Participant>(o.participant);
}

// What a tool says when it found nothing on the domain: a secure system is invisible to a
// participant without (or with other) security material, which is the usual reason.
inline std::string nothing_found(const util::Args& a, double waited_s) {
  const auto o = runtime::runtime_options(a);
  char b[64];
  std::snprintf(b, sizeof b, "%g", waited_s);
  std::string why =
      "nothing found on domain " + std::to_string(o.participant.domain_id) + " in " + b + " s; ";
  if (o.participant.security_dir.empty()) return why + "is it secured (--security)?";
  return why + "is it secured with this material (" + o.participant.security_dir +
         "), and is anything running?";
}

// A warp the QoS file cannot run at is refused before anything starts: prints which duration
// limits it, and returns false (the caller exits 2).
inline bool warp_supported(const char* command, const runtime::ExecutorOptions& o) {
  const std::string qos =
      o.participant.qos_file.empty() ? dds::default_qos_file() : o.participant.qos_file;
  const dds::WarpLimit l = dds::warp_limit(qos);
  if (dds::warp_allows(l.max_warp * dds::kMinScaledS, o.warp)) return true;
  std::fprintf(
      stderr,
      "%s: --warp %g is above %g, the highest %s allows: its %s would be %.2f ms, under the "
      "%g ms the runtime's timers support (Fast DDS 2.9 counts in whole milliseconds)\n",
      command, o.warp, std::floor(l.max_warp * 100) / 100, qos.c_str(), l.limited_by.c_str(),
      1e3 * (l.max_warp * dds::kMinScaledS) / o.warp, 1e3 * dds::kMinScaledS);
  return false;
}

}  // namespace taut::cli

#pragma once
// Shared pieces of the monitoring commands: option parsing and a participant for tools.
#include <sys/wait.h>
#include <atomic>
#include <chrono>
#include <cmath>

#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

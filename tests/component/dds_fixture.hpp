#pragma once
// Shared pieces of the component tests: a participant on the test's private domain.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "common/dds/participant.hpp"
#include "common/status/counters.hpp"
#include "taut/msg/health.h"
#include "tests/support/process.hpp"

namespace taut::test {

inline std::unique_ptr<dds::Participant> test_participant(int domain, double warp = 1.0) {
  dds::ParticipantOptions o;
  o.domain_id = domain;
  o.name = "taut-component-test";
  o.warp = warp;
  return std::make_unique<dds::Participant>(o);
}

inline const dds::TopicSpec& spec_of(std::string_view type_name) {
  for (const auto& t : dds::topics::kAll) {
    if (t.type_name == type_name) return t;
  }
  throw std::logic_error("no topic for type");
}

// Now, in Unix seconds: the shared --epoch of the processes a test starts.
inline double epoch_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// A component's counter in the newest of `samples` from it that carries the counter; -1 if none.
inline long health_counter(const std::vector<msg::Health>& samples, const std::string& component,
                           runtime::Counter counter) {
  for (auto it = samples.rbegin(); it != samples.rend(); ++it) {
    if (it->component_name() != component) continue;
    if (const auto v = runtime::find_counter(*it, counter)) return static_cast<long>(*v);
  }
  return -1;
}

// A file in the temp directory, named after this process, holding `text`.
inline std::string write_temp(const std::string& name, const std::string& text) {
  const auto path =
      std::filesystem::temp_directory_path() / ("taut-" + std::to_string(getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path.string();
}

// A binary's example config with the first `from` (e.g. "safe_hold_s: 10") replaced by `to`.
inline std::string edited_example(const std::string& binary, const std::string& from,
                                  const std::string& to) {
  std::string text = run({bin(binary), "--print-example-config"}).out;
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("no '" + from + "' in the example");
  return text.replace(at, from.size(), to);
}

}  // namespace taut::test

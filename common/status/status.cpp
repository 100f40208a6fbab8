#include "common/status/status.hpp"

#include <algorithm>
#include <cstdio>

namespace taut::runtime {

namespace {
std::mutex g_warn_mutex;
std::function<void(const std::string&)> g_warn_sink;
}  // namespace

void warn(const std::string& message) {
  std::lock_guard lock(g_warn_mutex);
  if (g_warn_sink) {
    g_warn_sink(message);
  } else {
    std::fprintf(stderr, "%s\n", message.c_str());
  }
}

void set_warning_sink(std::function<void(const std::string&)> sink) {
  std::lock_guard lock(g_warn_mutex);
  g_warn_sink = std::move(sink);
}

void Status::set_mode(std::string mode) {
  std::lock_guard lock(mutex_);
  mode_ = std::move(mode);
}

void Status::report_error(std::string message) {
  std::lock_guard lock(mutex_);
  ++errors_;
  last_error_ = std::move(message);
}

void Status::set_note(const std::string& key, std::string text) {
  std::lock_guard lock(mutex_);
  auto it =
      std::find_if(notes_.begin(), notes_.end(), [&](const auto& n) { return n.first == key; });
  if (text.empty()) {
    if (it != notes_.end()) notes_.erase(it);
  } else if (it != notes_.end()) {
    it->second = std::move(text);
  } else {
    notes_.emplace_back(key, std::move(text));
  }
}

std::vector<std::string> Status::notes() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const auto& n : notes_) out.push_back(n.second);
  return out;
}

void Status::set_counter(Counter counter, std::uint64_t value) {
  const std::string_view name = to_string(counter);
  std::lock_guard lock(mutex_);
  for (auto& [n, v] : counters_) {
    if (n == name) {
      v = value;
      return;
    }
  }
  counters_.emplace_back(std::string(name), value);
}

std::vector<std::pair<std::string, std::uint64_t>> Status::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

std::uint64_t Status::counter(Counter counter) const {
  const std::string_view name = to_string(counter);
  std::lock_guard lock(mutex_);
  for (const auto& [n, v] : counters_) {
    if (n == name) return v;
  }
  return 0;
}

void Status::add(const std::string& name, double sim_s, bool age) {
  std::lock_guard lock(mutex_);
  for (auto& l : latencies_) {
    if (l.name == name) {
      l.window.add(sim_s);
      return;
    }
  }
  latencies_.push_back({name, age, util::Window(1000)});
  latencies_.back().window.add(sim_s);
}

std::vector<Status::LatencyStats> Status::latencies() const {
  std::lock_guard lock(mutex_);
  std::vector<LatencyStats> out;
  for (const auto& l : latencies_) {
    const util::Summary s = l.window.summary();
    out.push_back({l.name, l.age, l.window.total_count(), s.p50, s.p99, l.window.all_time_max()});
  }
  return out;
}

std::string Status::mode() const {
  std::lock_guard lock(mutex_);
  return mode_;
}

std::string Status::last_error() const {
  std::lock_guard lock(mutex_);
  return last_error_;
}

}  // namespace taut::runtime

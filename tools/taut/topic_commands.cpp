// taut topic list | echo | hz
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "commands.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/topics.hpp"
#include "common/runtime/signals.hpp"
#include "common/util/stats.hpp"
#include "common/util/text.hpp"
#include "tool_support.hpp"

namespace taut::cli {

namespace {
using eprosima::fastrtps::rtps::GUID_t;
using std::chrono::steady_clock;

// Remote endpoints by topic, from the participant's discovery callbacks.
class Discovery : public JoinLog {
 public:
  struct Topic {
    std::string type;
    std::set<GUID_t> writers;
    std::set<GUID_t> readers;
  };

  void on_publisher_discovery(dds::fdds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERY_STATUS;
    saw_writer(info.info);
    update(info.info.topicName().to_string(), info.info.typeName().to_string(), info.info.guid(),
           true, info.status != S::REMOVED_WRITER);
  }
  void on_subscriber_discovery(dds::fdds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERY_STATUS;
    update(info.info.topicName().to_string(), info.info.typeName().to_string(), info.info.guid(),
           false, info.status != S::REMOVED_READER);
  }

  std::map<std::string, Topic> snapshot() const {
    std::lock_guard lock(mutex_);
    return topics_;
  }
  // Whether the topic has a writer now (a topic only read, or whose writers left, is not
  // there to be listed as expected).
  bool present(const std::string& topic) const {
    std::lock_guard lock(mutex_);
    const auto it = topics_.find(topic);
    return it != topics_.end() && !it->second.writers.empty();
  }
  std::string type_of(const std::string& topic) const {
    std::lock_guard lock(mutex_);
    auto it = topics_.find(topic);
    return it == topics_.end() || it->second.writers.empty() ? std::string() : it->second.type;
  }

 private:
  void update(const std::string& topic, const std::string& type, const GUID_t& guid, bool writer,
              bool present) {
    {
      std::lock_guard lock(mutex_);
      auto& t = topics_[topic];
      t.type = type;
      auto& set = writer ? t.writers : t.readers;
      if (present) {
        set.insert(guid);
      } else {
        set.erase(guid);
      }
      if (t.writers.empty() && t.readers.empty()) topics_.erase(topic);
    }
    runtime::StopSignal::notify();
  }
  mutable std::mutex mutex_;
  std::map<std::string, Topic> topics_;
};

// Waits until done() or the timeout; false on timeout or stop request.
bool wait_for(double timeout_s, const std::function<bool()>& done) {
  const auto deadline = std::chrono::system_clock::now() +
                        std::chrono::duration_cast<std::chrono::system_clock::duration>(
                            std::chrono::duration<double>(timeout_s));
  while (!done()) {
    if (runtime::StopSignal::requested() || std::chrono::system_clock::now() >= deadline) {
      return done();
    }
    runtime::StopSignal::wait_until(
        std::min(deadline, std::chrono::system_clock::now() + std::chrono::milliseconds(100)),
        done);
  }
  return true;
}

// The type name on the wire for TOPIC: Taut's table first, else ask discovery.
std::string resolve_type(const std::string& topic, const Discovery& discovery, double timeout_s) {
  if (const auto* spec = dds::find_topic(topic)) return std::string(spec->type_name);
  std::string type;
  wait_for(timeout_s, [&] {
    type = discovery.type_of(topic);
    return !type.empty();
  });
  return type;
}

std::vector<std::string> known_topic_names() {
  std::vector<std::string> names;
  for (const auto& t : dds::topics::kAll) names.emplace_back(t.name);
  return names;
}

dds::TopicSpec monitor_spec(const std::string& topic, const std::string& type) {
  // Strings live as long as the process (names are few).
  static std::vector<std::unique_ptr<std::string>> storage;
  storage.push_back(std::make_unique<std::string>(topic));
  const std::string_view name = *storage.back();
  storage.push_back(std::make_unique<std::string>(type));
  const std::string_view type_name = *storage.back();
  return dds::TopicSpec{name, type_name, "taut.monitor", 0.0};
}

}  // namespace

int topic_list(const std::vector<std::string>& args) {
  util::Args a;
  a.number("wait", "S", "listen for discovery this long, seconds", "1.5", 0.0, 3600.0)
      .option("expect", "TOPIC[,TOPIC]",
              "return as soon as each of these topics has a writer (exit 1 if not within --wait)")
      .flag("all", "also list Fast DDS internal topics");
  if (int rc = parse_or_exit(a, args, "taut topic list [options]",
                             "Lists the topics on the DDS domain with writer and reader counts.");
      rc >= 0) {
    return rc;
  }
  Discovery discovery;
  try {
    auto participant = tool_participant(a, "taut-topic-list", &discovery);
    const auto expected = util::split(a.get("expect"), ',');
    const bool all_seen = wait_for(a.get_double("wait"), [&] {
      if (expected.empty()) return false;
      for (const auto& t : expected) {
        if (!discovery.present(t)) return false;
      }
      return true;
    });
    const auto topics = discovery.snapshot();
    const bool any = std::any_of(topics.begin(), topics.end(), [](const auto& t) {
      return t.first.rfind("_fastdds", 0) != 0 &&
             !(t.second.writers.empty() && t.second.readers.empty());
    });
    if (!any) {
      std::fprintf(stderr, "taut topic list: %s\n", nothing_found(a, a.get_double("wait")).c_str());
      return 1;
    }
    std::size_t width = 5;
    for (const auto& [name, t] : topics) width = std::max(width, name.size());
    std::printf("%-*s  %-28s  %7s  %7s\n", static_cast<int>(width), "TOPIC", "TYPE", "WRITERS",
                "READERS");
    for (const auto& [name, t] : topics) {
      if (!a.has("all") && name.rfind("_fastdds", 0) == 0) {
        continue;
      }
      std::printf("%-*s  %-28s  %7zu  %7zu\n", static_cast<int>(width), name.c_str(),
                  t.type.c_str(), t.writers.size(), t.readers.size());
    }
    if (!expected.empty() && !all_seen) {
      std::fprintf(stderr, "taut topic list: not all of '%s' seen within %s s\n",
                   a.get("expect").c_str(), a.get("wait").c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut topic list: %s\n", e.what());
    return 2;
  }
  return 0;
}

int topic_echo(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("TOPIC", "topic name, e.g. taut/vehicle_state")
      .flag("json", "one JSON object per line instead of readable text")
      .integer("count", "N", "exit after N samples (0: run until stopped)", "0", 0, 1000000000)
      .number("timeout", "S", "give up (exit 1) if no sample arrives within S seconds (0: wait)",
              "0", 0.0, 1000000.0)
      .integer("max-array", "N", "readable text: show at most N array elements", "16", 0, 1000000)
      .option("qos-profile", "NAME",
              "data_reader profile for the subscription (default: taut.monitor.durable for "
              "taut/mission_goal and taut/health, whose writers keep their newest for late "
              "joiners, so the current goal shows at once; taut.monitor otherwise)");
  if (int rc = parse_or_exit(a, args, "taut topic echo TOPIC [options]",
                             "Prints the samples of a topic as they arrive.");
      rc >= 0) {
    return rc;
  }
  const std::string topic = a.positionals().at(0);
  Discovery discovery;
  try {
    auto participant = tool_participant(a, "taut-topic-echo", &discovery);
    const double timeout = a.get_double("timeout");
    const std::string type = resolve_type(topic, discovery, timeout > 0 ? timeout : 5.0);
    if (type.empty()) {
      const std::string hint = util::closest(topic, known_topic_names());
      std::fprintf(stderr, "taut topic echo: no writer of '%s' found%s\n", topic.c_str(),
                   hint.empty() ? "" : (" (did you mean " + hint + "?)").c_str());
      return 1;
    }
    const long count = a.get_int("count");
    const bool json = a.has("json");
    const auto max_array = static_cast<std::size_t>(std::max(1L, a.get_int("max-array")));
    long printed = 0;
    bool broken_pipe = false;
    const bool known = dds::dispatch_type(type, [&]<class T>(std::type_identity<T>) {
      dds::TopicSpec spec = monitor_spec(topic, type);
      std::string profile = a.get("qos-profile");
      if (profile.empty()) {
        const bool durable =
            spec.name == dds::topics::kMissionGoal.name || spec.name == dds::topics::kHealth.name;
        profile = durable ? "taut.monitor.durable" : "taut.monitor";
      }
      auto qos = participant->reader_qos(dds::TopicSpec{spec.name, spec.type_name, profile, 0.0});
      DataSignal data;
      typename dds::Reader<T>::Options opts;
      opts.on_event = data.callback();
      opts.qos = &qos;
      auto reader = std::make_unique<dds::Reader<T>>(*participant, spec, opts);
      const auto start = steady_clock::now();
      Rejoins rejoins("taut topic echo", a);
      std::vector<T> samples;
      while (!runtime::StopSignal::requested()) {
        data.clear();
        samples.clear();
        reader->take(samples, 0.0);
        for (auto& s : samples) {
          if (count > 0 && printed >= count) break;
          const std::string out =
              json ? dds::to_json(s) + "\n" : "---\n" + dds::to_text(s, max_array);
          if (std::fwrite(out.data(), 1, out.size(), stdout) != out.size() || std::fflush(stdout)) {
            broken_pipe = true;
            break;
          }
          ++printed;
        }
        if (broken_pipe || (count > 0 && printed >= count)) break;
        if (printed == 0 && timeout > 0 &&
            std::chrono::duration<double>(steady_clock::now() - start).count() > timeout) {
          break;
        }
        if (printed == 0 && rejoins.due(discovery)) {
          reader.reset();
          participant.reset();
          discovery.forget();
          participant = tool_participant(a, "taut-topic-echo", &discovery);
          reader = std::make_unique<dds::Reader<T>>(*participant, spec, opts);
          continue;
        }
        data.wait_for(std::chrono::milliseconds(200));
      }
    });
    if (!known) {
      std::fprintf(stderr, "taut topic echo: %s carries %s, which is not a Taut type\n",
                   topic.c_str(), type.c_str());
      return 2;
    }
    if (printed == 0) {
      std::fprintf(stderr, "taut topic echo: no sample on %s within %s s\n", topic.c_str(),
                   a.get("timeout").c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut topic echo: %s\n", e.what());
    return 2;
  }
  return 0;
}

namespace {

struct HzOptions {
  long reports = 0;  // 0: until stopped
  bool sim_time = false;
  double timeout_s = 10;
  std::size_t window = 100;
};

// Reads `topic` as T and prints its rate once a second over the window of periods; returns
// how many samples came (0: none within the timeout).
// `rejoin` replaces `participant` with a new one (Rejoins: a secure handshake stalled).
template <class T>
std::uint64_t measure_hz(std::unique_ptr<dds::Participant>& participant, Rejoins& rejoins,
                         const std::function<void()>& rejoin, const Discovery& discovery,
                         const std::string& topic, const std::string& type, const HzOptions& o) {
  util::Window periods(std::max<std::size_t>(2, o.window));
  double last_t = -1.0;
  std::uint64_t received = 0;
  DataSignal data;
  typename dds::Reader<T>::Options opts;
  opts.on_event = data.callback();
  const dds::TopicSpec spec = monitor_spec(topic, type);
  auto reader = std::make_unique<dds::Reader<T>>(*participant, spec, opts);
  std::vector<T> samples;
  std::vector<dds::SampleMeta> meta;
  auto drain = [&] {
    data.clear();
    samples.clear();
    meta.clear();
    reader->take(samples, 0.0, &meta);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      // Arrival times come from DDS's reception timestamps, not from when we woke up.
      const double t = o.sim_time ? samples[i].header().stamp_s() : meta[i].reception_wall_s;
      if (last_t >= 0.0) periods.add(t - last_t);
      last_t = t;
      ++received;
    }
  };
  const auto start = steady_clock::now();
  while (received == 0 && !runtime::StopSignal::requested() &&
         std::chrono::duration<double>(steady_clock::now() - start).count() < o.timeout_s) {
    drain();
    if (received) break;
    if (rejoins.due(discovery)) {
      reader.reset();
      rejoin();
      reader = std::make_unique<dds::Reader<T>>(*participant, spec, opts);
      continue;
    }
    data.wait_for(std::chrono::milliseconds(200));
  }
  if (received == 0) return 0;
  long reported = 0;
  auto next_report = std::chrono::system_clock::now() + std::chrono::seconds(1);
  while (!runtime::StopSignal::requested() && (o.reports == 0 || reported < o.reports)) {
    data.wait_until(next_report);
    drain();
    if (std::chrono::system_clock::now() < next_report) continue;
    next_report += std::chrono::seconds(1);
    const auto st = periods.summary();
    if (st.count == 0) {
      std::printf("no new messages\n");
    } else {
      std::printf("average rate: %.3f\n\tmin: %.4fs max: %.4fs std dev: %.5fs window: %zu\n",
                  st.mean > 0 ? 1.0 / st.mean : 0.0, st.min, st.max, st.stddev, st.count + 1);
    }
    std::fflush(stdout);
    ++reported;
  }
  return received;
}

}  // namespace

int topic_hz(const std::vector<std::string>& args) {
  util::Args a;
  a.positional("TOPIC", "topic name, e.g. taut/sonar_image")
      .integer("window", "N", "periods in the statistics window", "100", 2, 100000)
      .integer("count", "N", "exit after N reports (0: run until stopped)", "0", 0, 1000000000)
      .number("timeout", "S", "give up (exit 1) if no sample arrives within S seconds", "10", 0.0,
              1000000.0)
      .flag("sim-time", "measure periods between header stamps (sim time) instead of arrivals");
  if (int rc = parse_or_exit(
          a, args, "taut topic hz TOPIC [options]",
          "Reports the receive rate of a topic once a second: average rate, and min, max and\n"
          "standard deviation of the period over the window (like `ros2 topic hz`).");
      rc >= 0) {
    return rc;
  }
  const std::string topic = a.positionals().at(0);
  Discovery discovery;
  try {
    auto participant = tool_participant(a, "taut-topic-hz", &discovery);
    HzOptions o;
    o.timeout_s = a.get_double("timeout");
    o.reports = a.get_int("count");
    o.sim_time = a.has("sim-time");
    o.window = static_cast<std::size_t>(a.get_int("window"));
    const std::string type = resolve_type(topic, discovery, o.timeout_s);
    if (type.empty()) {
      std::fprintf(stderr, "taut topic hz: no writer of '%s' found\n", topic.c_str());
      return 1;
    }
    std::uint64_t received = 0;
    Rejoins rejoins("taut topic hz", a);
    const bool known = dds::dispatch_type(type, [&]<class T>(std::type_identity<T>) {
      received = measure_hz<T>(
          participant, rejoins,
          [&] {
            participant.reset();
            discovery.forget();
            participant = tool_participant(a, "taut-topic-hz", &discovery);
          },
          discovery, topic, type, o);
    });
    if (!known) {
      std::fprintf(stderr, "taut topic hz: %s carries %s, which is not a Taut type\n",
                   topic.c_str(), type.c_str());
      return 2;
    }
    if (received == 0) {
      std::fprintf(stderr, "taut topic hz: no sample on %s within %s s\n", topic.c_str(),
                   a.get("timeout").c_str());
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut topic hz: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace taut::cli

// taut health: one line per component from the Health samples on the domain.
#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "commands.hpp"
#include "common/dds/msg_codec.hpp"
#include "common/dds/reader.hpp"
#include "common/runtime/signals.hpp"
#include "common/util/text.hpp"
#include "tool_support.hpp"

namespace taut::cli {

namespace {
struct Totals {
  std::uint64_t deadline_misses = 0, liveliness = 0, lost = 0, rejected = 0;
};

Totals totals(const msg::Health& h) {
  Totals t;
  for (const auto& e : h.topics()) {
    t.deadline_misses += e.deadline_misses();
    t.liveliness += e.liveliness_changes();
    t.lost += e.lost();
    t.rejected += e.rejected();
  }
  return t;
}

std::string key_of(const msg::Health& h) {
  return h.component_name() + "@" + h.host() + ":" + std::to_string(h.pid());
}

void print_table(const std::map<std::string, msg::Health>& latest, bool per_topic) {
  std::printf("%-16s %-12s %7s %-12s %-16s %8s %8s %8s %8s %6s %5s %5s %5s %5s  %s\n", "COMPONENT",
              "HOST", "PID", "STATE", "MODE", "CYCLES", "P50_MS", "P99_MS", "MAX_MS", "DLMISS",
              "LIVE", "LOST", "REJ", "ERR", "LAST_ERROR");
  for (const auto& [key, h] : latest) {
    const Totals t = totals(h);
    std::string state(msg::enum_name(h.state()));
    if (state.rfind("STATE_", 0) == 0) state = state.substr(6);
    std::printf(
        "%-16s %-12s %7u %-12s %-16s %8llu %8.3f %8.3f %8.3f %6llu %5llu %5llu %5llu %5llu  %s\n",
        h.component_name().c_str(), h.host().substr(0, 12).c_str(), h.pid(), state.c_str(),
        h.mode().empty() ? "-" : h.mode().c_str(), static_cast<unsigned long long>(h.cycles()),
        h.cycle_p50_s() * 1e3, h.cycle_p99_s() * 1e3, h.cycle_max_s() * 1e3,
        static_cast<unsigned long long>(t.deadline_misses),
        static_cast<unsigned long long>(t.liveliness), static_cast<unsigned long long>(t.lost),
        static_cast<unsigned long long>(t.rejected), static_cast<unsigned long long>(h.errors()),
        h.last_error().empty() ? "-" : h.last_error().c_str());
    if (!h.latencies().empty()) {  // latencies (wall) and ages (sim) of what it publishes
      std::printf("    ms p50/p99/max:");
      for (const auto& l : h.latencies()) {
        std::printf(" %s %.2f/%.2f/%.2f%s", l.name().c_str(), l.p50_s() * 1e3, l.p99_s() * 1e3,
                    l.max_s() * 1e3, l.sim_time() ? " (sim)" : "");
      }
      std::printf("\n");
    }
    for (const auto& n : h.notes()) std::printf("    note: %s\n", n.c_str());
    if (per_topic) {
      for (const auto& e : h.topics()) {
        std::printf(
            "    %-6s %-24s matched %u samples %llu deadline %.0fms misses %llu max_gap %.0fms "
            "liveliness %llu lost %llu rejected %llu age %.3fs\n",
            e.is_writer() ? "out" : "in", e.topic().c_str(), e.matched(),
            static_cast<unsigned long long>(e.samples()), e.deadline_s() * 1e3,
            static_cast<unsigned long long>(e.deadline_misses()), e.max_gap_s() * 1e3,
            static_cast<unsigned long long>(e.liveliness_changes()),
            static_cast<unsigned long long>(e.lost()),
            static_cast<unsigned long long>(e.rejected()), e.last_sample_age_s());
      }
    }
  }
  std::fflush(stdout);
}
}  // namespace

int health(const std::vector<std::string>& args) {
  util::Args a;
  a.number("wait", "S", "collect Health samples this long, seconds", "2.5", 0.0, 3600.0)
      .option("expect", "NAME[,NAME]",
              "return as soon as these components report past configuration")
      .flag("topics", "also show each component's per-topic counters")
      .flag("json", "print the latest Health sample of each component as JSON lines")
      .flag("watch", "reprint the table every second until stopped");
  if (int rc = parse_or_exit(a, args, "taut health [options]",
                             "Shows the latest Health sample of every component on the domain.");
      rc >= 0) {
    return rc;
  }
  try {
    // A participant, its listener and its Health reader: made again as a new participant
    // when a secure handshake stalls (JoinLog::stalled), keeping what was already received.
    struct Session {
      JoinLog joins;
      std::unique_ptr<dds::Participant> participant;
      std::unique_ptr<dds::Reader<msg::Health>> reader;
    };
    DataSignal data;
    auto join = [&] {
      auto s = std::make_unique<Session>();
      s->participant = tool_participant(a, "taut-health", &s->joins);
      // Reliable and durable, without deadline or lease: matches every Health writer whatever
      // its warp, and hands over each one's last sample at once.
      const auto qos = s->participant->reader_qos(dds::TopicSpec{
          dds::topics::kHealth.name, dds::topics::kHealth.type_name, "taut.monitor.durable", 0.0});
      dds::Reader<msg::Health>::Options opts;
      opts.on_event = data.callback();
      opts.qos = &qos;
      s->reader =
          std::make_unique<dds::Reader<msg::Health>>(*s->participant, dds::topics::kHealth, opts);
      return s;
    };
    auto session = join();
    std::map<std::string, msg::Health> latest;
    auto drain = [&] {
      data.clear();
      std::vector<msg::Health> samples;
      session->reader->take(samples, 0.0);
      for (auto& h : samples) latest[key_of(h)] = std::move(h);
    };
    const auto expected_list = util::split(a.get("expect"), ',');
    const std::set<std::string> expected(expected_list.begin(), expected_list.end());
    auto all_expected = [&] {
      if (expected.empty()) return false;
      std::set<std::string> seen;
      for (const auto& [k, h] : latest) {
        // Reported and past configuration (a component publishes its lifecycle too).
        if (h.state() != msg::STATE_UNCONFIGURED && h.state() != msg::STATE_INACTIVE) {
          seen.insert(h.component_name());
        }
      }
      for (const auto& n : expected) {
        if (!seen.count(n)) return false;
      }
      return true;
    };
    Rejoins rejoins("taut health", a);
    const auto deadline = std::chrono::system_clock::now() +
                          std::chrono::milliseconds(static_cast<long>(a.get_double("wait") * 1e3));
    while (!runtime::StopSignal::requested()) {
      drain();
      if (all_expected() || std::chrono::system_clock::now() >= deadline) break;
      if (rejoins.due(session->joins)) {
        session.reset();
        session = join();
        continue;
      }
      data.wait_until(
          std::min(deadline, std::chrono::system_clock::now() + std::chrono::milliseconds(250)));
    }
    const bool ok = expected.empty() || all_expected();
    if (latest.empty() && !a.has("watch")) {
      std::fprintf(stderr, "taut health: no Health: %s\n",
                   nothing_found(a, a.get_double("wait")).c_str());
      return 1;
    }
    while (true) {
      if (a.has("json")) {
        for (const auto& [k, h] : latest) std::printf("%s\n", dds::to_json(h).c_str());
        std::fflush(stdout);
      } else {
        print_table(latest, a.has("topics"));
      }
      if (!a.has("watch")) break;
      runtime::StopSignal::wait_until(std::chrono::system_clock::now() + std::chrono::seconds(1),
                                      nullptr);
      if (runtime::StopSignal::requested()) break;
      drain();
      if (!a.has("json")) std::printf("\n");
    }
    if (!ok) {
      std::fprintf(stderr, "taut health: not every one of '%s' reported within %s s\n",
                   a.get("expect").c_str(), a.get("wait").c_str());
      for (const auto& n : expected) {
        bool seen = false;
        for (const auto& [k, h] : latest) seen = seen || h.component_name() == n;
        if (!seen) {
          std::fprintf(stderr, "  %s: no Health; %s\n", n.c_str(),
                       session->joins.explain(n, std::string(dds::topics::kHealth.name)).c_str());
        }
      }
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut health: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace taut::cli

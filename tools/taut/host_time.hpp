#pragma once
// How much of a stretch of wall time the host held a CPU, from the stall monitor's holdoffs,
// and whether that is what made a stream miss its deadline.
//
// A gap of `gap_s` between two samples (two writes, or two receptions) ends at `end_s`. Within
// it the host held CPU c for H_c seconds (the union of c's monitor thread's late wake-ups). The
// miss is the host's when gap - max_c H_c is within the deadline: given the time the host took
// from one CPU, the stream would have kept its deadline. Which CPU the stream's threads were on
// is not known, so the most-held one stands in; held time on two CPUs is not added up, though
// a writer held on one and its reader on the other would be delayed by both. The monitor's
// threads sleep 2 ms, so H_c under-counts a long holdoff by up to that much. Both err on the
// side of blaming Taut.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "common/util/text.hpp"
#include "tools/taut/stall_monitor.hpp"

namespace taut::cli {

// The recording's text of host stalls or holdoffs, "start,duration,n;..." (Unix seconds,
// seconds): n is how many CPUs saw a stall (HostStall::cpus) or which CPU saw a holdoff
// (HostStall::cpu). Stalls recorded before per-CPU monitoring have no n.
enum class SpanCount { kCpus, kCpu };

inline std::string spans_text(const std::vector<HostStall>& spans, SpanCount n) {
  std::string out;
  for (const auto& h : spans) {
    char b[64];
    std::snprintf(b, sizeof b, "%s%.6f,%.6f,%d", out.empty() ? "" : ";", h.start_wall_s, h.duration_s,
                  n == SpanCount::kCpus ? h.cpus : h.cpu);
    out += b;
  }
  return out;
}

inline std::vector<HostStall> parse_spans(const std::string& text, SpanCount n) {
  std::vector<HostStall> out;
  for (const auto& item : util::split(text, ';')) {
    const auto parts = util::split(item, ',');
    if (parts.size() != 2 && parts.size() != 3) continue;
    HostStall h{std::stod(parts[0]), std::stod(parts[1])};
    if (parts.size() == 3) (n == SpanCount::kCpus ? h.cpus : h.cpu) = std::stoi(parts[2]);
    out.push_back(h);
  }
  return out;
}

class HostTime {
 public:
  HostTime() = default;
  // Any order, overlapping or not, each with the CPU that saw it (HostStall::cpu).
  explicit HostTime(const std::vector<HostStall>& holdoffs) {
    std::map<int, std::vector<HostStall>> by_cpu;
    for (const auto& h : holdoffs) by_cpu[h.cpu].push_back(h);
    for (auto& [cpu, list] : by_cpu) {
      Cpu c;
      c.spans = merge_stalls(std::move(list));
      for (const auto& s : c.spans) {
        c.before.push_back(c.total);
        c.total += s.duration_s;
      }
      cpus_.push_back(std::move(c));
    }
  }

  // Seconds of [a, b] in which the host held the most-held CPU of that stretch.
  double within(double a, double b) const {
    double most = 0;
    if (b <= a) return 0.0;
    for (const auto& c : cpus_) most = std::max(most, c.held_until(b) - c.held_until(a));
    return most;
  }

  // A gap over the deadline that the host's held time accounts for (see the file comment).
  bool explains(double end_s, double gap_s, double deadline_s) const {
    return gap_s - within(end_s - gap_s, end_s) <= deadline_s;
  }

 private:
  struct Cpu {
    std::vector<HostStall> spans;  // disjoint, in time order
    std::vector<double> before;    // held seconds before each span
    double total = 0;
    // Held seconds from the first span up to t.
    double held_until(double t) const {
      // The last span starting at or before t.
      auto it = std::upper_bound(spans.begin(), spans.end(), t,
                                 [](double v, const HostStall& s) { return v < s.start_wall_s; });
      if (it == spans.begin()) return 0.0;
      const std::size_t i = static_cast<std::size_t>(it - spans.begin()) - 1;
      return before[i] + std::min(spans[i].duration_s, t - spans[i].start_wall_s);
    }
  };
  std::vector<Cpu> cpus_;
};

// One endpoint's deadline misses as its Health samples counted them, and its late gaps.
struct MissInterval {
  double end_s;            // [s, Unix wall] reception of the Health sample that ends it
  std::uint64_t misses;    // the endpoint's misses so far
  bool complete = true;    // every late gap that ended in it is in the sample (at most 8 are)
};
struct LateGapCharge {
  double reached_s;        // [s, Unix wall] when the gap reached the deadline
  std::uint64_t misses;    // deadlines it spans: the misses Fast DDS counted for it
  bool hosts;              // the host's held time explains it (HostTime::explains)
};

// Of the misses counted in intervals ending after `from_s`, those the host explains. Each
// interval's growth is charged to the gaps that reached the deadline in it, those the host
// does not explain first; the host's share is what the others then cover. A late gap ends
// after its miss was counted, so it may come in the next sample: every gap is looked at, by
// when it reached the deadline, `slack_s` either side for Health's own delivery. Where a
// sample carried fewer gaps than it counted, its interval and the one before it get no excuse.
inline std::uint64_t misses_the_host_explains(const std::vector<MissInterval>& intervals,
                                              std::vector<LateGapCharge> gaps, double from_s,
                                              double slack_s = 0.25) {
  std::uint64_t by_host = 0;
  for (std::size_t k = 1; k < intervals.size(); ++k) {
    const MissInterval& now = intervals[k];
    const MissInterval& before = intervals[k - 1];
    if (now.end_s <= from_s || now.misses <= before.misses) continue;
    if (!now.complete || (k + 1 < intervals.size() && !intervals[k + 1].complete)) continue;
    std::uint64_t need = now.misses - before.misses;
    for (const bool hosts : {false, true}) {
      for (auto& g : gaps) {
        if (need == 0) break;
        if (g.hosts != hosts || g.reached_s <= before.end_s - slack_s || g.reached_s > now.end_s + slack_s) continue;
        const std::uint64_t take = std::min(need, g.misses);
        g.misses -= take;
        need -= take;
        if (hosts) by_host += take;
      }
    }
  }
  return by_host;
}

}  // namespace taut::cli

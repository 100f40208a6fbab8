#pragma once
// Each process's CPU and RSS over a long run, from the cpu_time_ms and rss_kib counters every
// component's Health carries (so it works for processes on any machine): per-process totals,
// memory growth per hour fitted after a warm-up, a CSV and two figures.

#include <cstdint>
#include <string>
#include <vector>

#include "taut/msg/health.h"

namespace taut::analysis {

struct UsageSample {
  double t_s = 0;  // [s, wall] since the start of the soak
  std::string component, host;
  std::uint32_t pid = 0;
  double cpu_s = 0;    // [s] CPU time since the process started
  double rss_kib = 0;  // [KiB] resident set
};

// A sample from a Health, or false if it carries no usage counters.
bool usage_of(const msg::Health& h, double t_s, UsageSample& out);

struct UsageSummary {
  std::string component, host;
  std::uint32_t pid = 0;  // the last incarnation's (the totals are over it)
  int incarnations = 0;   // pids seen
  std::size_t samples = 0;
  double span_s = 0;       // [s, wall] first to last sample
  double cpu_percent = 0;  // CPU time / wall time over the span, 100 = one core
  double rss_first_kib = 0, rss_last_kib = 0, rss_max_kib = 0;
  double rss_growth_kib_per_h = 0;  // least-squares slope over the samples after the warm-up
  double fit_from_s = 0;            // [s, wall] where that fit starts
};

// One summary per component, by name. The fit skips samples before `warm_up_s` unless fewer
// than ten would remain (then it uses them all and says so in fit_from_s).
std::vector<UsageSummary> summarize_usage(const std::vector<UsageSample>& samples,
                                          double warm_up_s);

std::string usage_table(const std::vector<UsageSummary>& s);
// processes.csv: t_s,component,host,pid,cpu_s,rss_kib. Throws std::runtime_error naming the file.
void write_usage_csv(const std::vector<UsageSample>& samples, const std::string& path);
// rss.png/svg (RSS over time) and cpu.png/svg (CPU % over 10 s windows) in `dir`; their paths.
std::vector<std::string> draw_usage_plots(const std::vector<UsageSample>& samples,
                                          const std::string& dir);

}  // namespace taut::analysis

#include "common/summaries/process_usage.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

#include "common/plot/figure.hpp"
#include "common/status/counters.hpp"
#include "common/util/stats.hpp"

namespace taut::analysis {

bool usage_of(const msg::Health& h, double t_s, UsageSample& out) {
  const auto cpu_ms = runtime::find_counter(h, runtime::Counter::kCpuTimeMs);
  const auto rss_kib = runtime::find_counter(h, runtime::Counter::kRssKib);
  out.cpu_s = 1e-3 * static_cast<double>(cpu_ms.value_or(0));
  out.rss_kib = static_cast<double>(rss_kib.value_or(0));
  out.t_s = t_s;
  out.component = h.component_name();
  out.host = h.host();
  out.pid = h.pid();
  return cpu_ms && rss_kib;
}

namespace {
std::map<std::string, std::vector<const UsageSample*>> by_component(
    const std::vector<UsageSample>& samples) {
  std::map<std::string, std::vector<const UsageSample*>> out;
  for (const auto& s : samples) out[s.component].push_back(&s);
  for (auto& [name, v] : out) {
    std::stable_sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->t_s < b->t_s; });
  }
  return out;
}
}  // namespace

std::vector<UsageSummary> summarize_usage(const std::vector<UsageSample>& samples,
                                          double warm_up_s) {
  std::vector<UsageSummary> out;
  for (const auto& [name, all] : by_component(samples)) {
    UsageSummary u;
    u.component = name;
    u.host = all.back()->host;
    u.pid = all.back()->pid;
    std::vector<std::uint32_t> pids;
    for (const auto* s : all) {
      if (std::find(pids.begin(), pids.end(), s->pid) == pids.end()) pids.push_back(s->pid);
    }
    u.incarnations = static_cast<int>(pids.size());
    std::vector<const UsageSample*> v;  // the last incarnation's
    for (const auto* s : all) {
      if (s->pid == u.pid) v.push_back(s);
    }
    if (v.empty()) continue;
    u.samples = v.size();
    u.span_s = v.back()->t_s - v.front()->t_s;
    u.cpu_percent = u.span_s > 0 ? 100.0 * (v.back()->cpu_s - v.front()->cpu_s) / u.span_s : 0.0;
    u.rss_first_kib = v.front()->rss_kib;
    u.rss_last_kib = v.back()->rss_kib;
    for (const auto* s : v) u.rss_max_kib = std::max(u.rss_max_kib, s->rss_kib);
    std::vector<double> t, rss;
    for (const auto* s : v) {
      if (s->t_s >= warm_up_s) {
        t.push_back(s->t_s);
        rss.push_back(s->rss_kib);
      }
    }
    if (t.size() < 10) {
      t.clear();
      rss.clear();
      for (const auto* s : v) {
        t.push_back(s->t_s);
        rss.push_back(s->rss_kib);
      }
    }
    u.fit_from_s = t.empty() ? 0 : t.front();
    u.rss_growth_kib_per_h = 3600.0 * util::least_squares_slope(t, rss);
    out.push_back(u);
  }
  return out;
}

std::string usage_table(const std::vector<UsageSummary>& s) {
  std::string out =
      "    process          host          pid  CPU %  RSS first   last    max MiB  growth MiB/h  "
      "fit from\n";
  char b[256];
  for (const auto& u : s) {
    std::snprintf(b, sizeof b, "    %-16s %-12s %5u %6.1f %10.1f %6.1f %6.1f %+13.2f  %6.0f s%s\n",
                  u.component.c_str(), u.host.substr(0, 12).c_str(), u.pid, u.cpu_percent,
                  u.rss_first_kib / 1024, u.rss_last_kib / 1024, u.rss_max_kib / 1024,
                  u.rss_growth_kib_per_h / 1024, u.fit_from_s,
                  u.incarnations > 1 ? "  (restarted: last process only)" : "");
    out += b;
  }
  return out;
}

void write_usage_csv(const std::vector<UsageSample>& samples, const std::string& path) {
  std::ofstream f(path);
  f << "t_s,component,host,pid,cpu_s,rss_kib\n";
  char b[256];
  for (const auto& s : samples) {
    std::snprintf(b, sizeof b, "%.3f,%s,%s,%u,%.3f,%.0f\n", s.t_s, s.component.c_str(),
                  s.host.c_str(), s.pid, s.cpu_s, s.rss_kib);
    f << b;
  }
  if (!f) throw std::runtime_error("cannot write " + path);
}

std::vector<std::string> draw_usage_plots(const std::vector<UsageSample>& samples,
                                          const std::string& dir) {
  using plot::Points;
  using plot::Style;
  const plot::Color palette[] = {{0.12, 0.47, 0.71, 1}, {1.0, 0.5, 0.05, 1},
                                 {0.17, 0.63, 0.17, 1}, {0.84, 0.15, 0.16, 1},
                                 {0.58, 0.4, 0.74, 1},  {0.55, 0.34, 0.29, 1}};
  plot::Figure rss(1100, 500, "Resident memory of each process");
  rss.set_labels("time since the soak started [min, wall]", "RSS [MiB]");
  plot::Figure cpu(1100, 500, "CPU of each process (10 s windows; 100 % = one core)");
  cpu.set_labels("time since the soak started [min, wall]", "CPU [%]");
  double t_max = 1.0 / 60, rss_max = 1, cpu_max = 1;
  std::size_t i = 0;
  for (const auto& [name, v] : by_component(samples)) {
    const Style st{palette[i++ % 6], {0, 0, 0, 0}, 1.6, {}};
    Points r, c;
    const UsageSample* from = nullptr;
    for (const auto* s : v) {
      r.push_back({s->t_s / 60, s->rss_kib / 1024});
      rss_max = std::max(rss_max, s->rss_kib / 1024);
      t_max = std::max(t_max, s->t_s / 60);
      if (from && from->pid != s->pid) from = nullptr;  // a restart: start a new window
      if (!from) {
        from = s;
      } else if (s->t_s - from->t_s >= 10) {
        const double pct = 100 * (s->cpu_s - from->cpu_s) / (s->t_s - from->t_s);
        c.push_back({0.5 * (s->t_s + from->t_s) / 60, pct});
        cpu_max = std::max(cpu_max, pct);
        from = s;
      }
    }
    rss.polyline(r, st);
    cpu.polyline(c, st);
    rss.legend(name, st);
    cpu.legend(name, st);
  }
  rss.set_limits(0, t_max, 0, rss_max * 1.15, false);
  cpu.set_limits(0, t_max, 0, cpu_max * 1.15, false);
  std::vector<std::string> files{dir + "/rss.png", dir + "/rss.svg", dir + "/cpu.png",
                                 dir + "/cpu.svg"};
  rss.save_png(files[0]);
  rss.save_svg(files[1]);
  cpu.save_png(files[2]);
  cpu.save_svg(files[3]);
  return files;
}

}  // namespace taut::analysis

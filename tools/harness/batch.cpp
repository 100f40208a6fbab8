#include "tools/harness/batch.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <numbers>
#include <random>
#include <set>
#include <thread>

#include "common/analysis/run_plots.hpp"
#include "common/geometry/geometry.hpp"
#include "common/planning/planner.hpp"
#include "common/plot/figure.hpp"
#include "common/runtime/status.hpp"
#include "common/scenario/random_field.hpp"
#include "common/util/stats.hpp"
#include "tools/harness/simulation.hpp"

namespace taut::harness {
using analysis::RunSummary;
using analysis::write_run_outputs;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// One mission of the batch, drawn from its seed.
scenario::Mission draw_mission(BatchFamily family, std::uint32_t seed, double clearance_m) {
  std::mt19937 rng(seed * 2654435761u + 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  scenario::Mission m;
  auto& p = m.params;
  p.name = (family == BatchFamily::kWall ? "wall-" : "random-") + std::to_string(seed);
  p.speed_mps = 1.5;
  p.clearance_m = clearance_m;
  p.goal_tolerance_m = 5;
  p.collision_distance_m = 0.8;
  p.current.model = "constant";
  p.current.use_estimate = false;
  if (family == BatchFamily::kRandom) {
    scenario::RandomFieldParams f;
    f.seed = seed;
    f.obstacles = 4 + static_cast<int>(unit(rng) * 11);  // 4..14
    f.size_min_m = 10;
    f.size_max_m = 20 + 30 * unit(rng);  // up to 20..50 m across
    f.length_m = 400;
    f.width_m = 200;
    p.current.speed_mps = 0.75 * unit(rng);  // up to half of c_u
    p.current.direction_deg = 360 * unit(rng);
    p.timeout_s = 1200;
    while (true) {
      try {
        m.scenario = scenario::random_field(f);
        break;
      } catch (const std::runtime_error&) {
        --f.obstacles;  // too crowded for these sizes: one fewer
      }
    }
  } else {
    // Fig. 5's family: a wall across the way 100 m ahead, one end short, the other long.
    const double short_end = 40 + 260 * unit(rng);   // 40..300 m
    const double long_end = 400 + 1600 * unit(rng);  // 400..2000 m
    const bool short_west = unit(rng) < 0.5;
    const double west = short_west ? short_end : long_end, east = short_west ? long_end : short_end;
    p.current.speed_mps = 0.5144;
    p.current.direction_deg = 180;
    p.timeout_s = 6000;
    m.scenario.name = p.name;
    m.scenario.start = geometry::Point(0, 0);
    m.scenario.goal = geometry::Point(200, 0);
    scenario::Obstacle wall;
    wall.name = "wall";
    wall.shape = geometry::make_polygon({{100, -west}, {102, -west}, {102, east}, {100, east}});
    m.scenario.obstacles.push_back(wall);
  }
  m.params.scenario = "<batch " + p.name + ">";
  m.scenario_file = m.params.scenario;
  m.file = m.params.scenario;
  return m;
}

// The optimal travel time in the fully known map: the same planner, given the true obstacles
// grown by d_c.
double optimal_time(const scenario::Mission& m) {
  planning::Problem pr;
  pr.start = m.scenario.start;
  pr.goal = m.scenario.goal;
  pr.cb = geometry::grow(m.scenario.obstacle_union(), m.params.clearance_m);
  pr.c_u_mps = m.params.speed_mps;
  pr.c_v_mps = m.params.current.speed_mps;
  pr.psi_c_rad = m.params.current.direction_deg * kDeg;
  planning::Planner planner;
  const auto plan = planner.plan(pr);
  if (plan.status == planning::Status::kNoPath) return std::numeric_limits<double>::infinity();
  // To the same end condition as the flight: the goal disc, not the goal point.
  return planning::time_to_disc(plan, m.scenario.goal, m.params.goal_tolerance_m);
}

void histogram(const std::vector<double>& ratios, const std::string& title,
               const std::string& path) {
  plot::Figure f(900, 500, title);
  f.set_labels("competitive ratio (online travel time / optimal travel time)", "missions");
  std::vector<double> finite;
  for (double r : ratios) {
    if (std::isfinite(r)) finite.push_back(r);
  }
  if (finite.empty()) finite.push_back(1.0);
  const double lo = std::min(1.0, *std::min_element(finite.begin(), finite.end()));
  const double hi = std::max(lo + 0.05, *std::max_element(finite.begin(), finite.end()));
  const int bins = 30;
  const double w = (hi - lo) / bins;
  std::vector<int> counts(bins, 0);
  for (double r : finite) counts[std::min(bins - 1, static_cast<int>((r - lo) / w))]++;
  const int top = *std::max_element(counts.begin(), counts.end());
  f.set_limits(lo, hi, 0, top * 1.1 + 1, false);
  const plot::Style bar{{0.1, 0.3, 0.7, 1}, {0.3, 0.5, 0.9, 0.7}, 0.8, {}};
  for (int i = 0; i < bins; ++i) {
    if (counts[i] == 0) continue;
    const double x0 = lo + i * w, x1 = x0 + w;
    f.polygon({{x0, 0},
               {x1, 0},
               {x1, static_cast<double>(counts[i])},
               {x0, static_cast<double>(counts[i])}},
              bar);
  }
  f.save_png(path + ".png");
  f.save_svg(path + ".svg");
}
}  // namespace

int run_batch(const BatchOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  const bool wall = o.family == BatchFamily::kWall;
  const double clearance = o.clearance_m > 0 ? o.clearance_m : (wall ? 40.0 : 10.0);
  struct Row {
    std::uint32_t seed = 0;
    std::size_t obstacles = 0;
    double current_mps = 0, current_deg = 0;
    std::string outcome;
    double travel_s = 0, optimal_s = 0, ratio = 0, clearance_m = 0, length_m = 0;
    bool clearance_ok = false;  // at least d_c less the navigation tolerance all along
    double planner_p99_s = 0;
    std::vector<double> planner_times;
    double wall_s = 0;
  };
  std::vector<Row> rows(static_cast<std::size_t>(o.count));
  std::set<std::string> warnings;
  std::mutex warn_mutex;
  runtime::set_warning_sink([&](const std::string& w) {
    std::lock_guard lock(warn_mutex);
    warnings.insert(w);
  });
  std::atomic<int> next{0}, done{0};
  std::mutex print_mutex;
  const bool tty = ::isatty(1);
  auto progress = [&] {
    std::lock_guard lock(print_mutex);
    const int d = done.load();
    const int width = 40;
    const int filled = o.count ? d * width / o.count : width;
    if (tty) {
      std::printf("\r  [%s%s] %d/%d", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                  std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), d, o.count);
    } else if (o.count < 10 || d % std::max(1, o.count / 10) == 0 || d == o.count) {
      std::printf("  %d/%d missions\n", d, o.count);
    }
    std::fflush(stdout);
  };
  auto worker = [&] {
    for (int i; (i = next++) < o.count;) {
      const std::uint32_t seed = o.seed + static_cast<std::uint32_t>(i);
      const scenario::Mission m = draw_mission(o.family, seed, clearance);
      Row& r = rows[static_cast<std::size_t>(i)];
      r.seed = seed;
      r.obstacles = m.scenario.obstacles.size();
      r.current_mps = m.params.current.speed_mps;
      r.current_deg = m.params.current.direction_deg;
      SimOptions so;
      so.seed = seed;
      so.record_pings = false;
      so.config_files = o.config_files;
      const SimResult sr = simulate(m, so);
      const RunSummary s = summarize_run(sr.data, m);
      if (o.plots) {
        const std::string dir = o.out_dir + "/" + std::to_string(seed);
        std::filesystem::create_directories(dir);
        std::ofstream(dir + "/scenario.yaml") << scenario::scenario_yaml(m.scenario);
        write_run_outputs(sr.data, m, dir, true);
      }
      r.outcome = std::string(to_string(sr.outcome));
      r.travel_s = s.travel_time_s;
      r.optimal_s = optimal_time(m);
      r.ratio = sr.outcome == Outcome::kGoalReached ? r.travel_s / r.optimal_s
                                                    : std::numeric_limits<double>::infinity();
      r.clearance_m = s.min_clearance_m;
      r.clearance_ok = s.clearance_ok;
      r.length_m = s.path_length_m;
      r.planner_p99_s = s.planner_time_s.p99;
      for (const auto& p : sr.data.paths) r.planner_times.push_back(p.planning_time_s());
      r.wall_s = sr.wall_s;
      ++done;
      progress();
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < std::max(1, o.jobs); ++j) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  runtime::set_warning_sink(nullptr);
  if (tty) std::printf("\n");

  // CSV, one row per mission.
  std::ofstream csv(o.out_dir + "/batch.csv");
  csv << "seed,obstacles,current_mps,current_dir_deg,outcome,travel_time_s,optimal_time_s,"
         "competitive_ratio,min_clearance_m,clearance_ok,path_length_m,planner_p99_s,wall_s\n";
  std::vector<double> ratios, clearances, planner;
  int success = 0, collisions = 0, timeouts = 0, too_close = 0;
  for (const auto& r : rows) {
    char b[512];
    std::snprintf(b, sizeof b, "%u,%zu,%.4f,%.2f,%s,%.3f,%.3f,%.5f,%.3f,%d,%.2f,%.6f,%.2f\n",
                  r.seed, r.obstacles, r.current_mps, r.current_deg, r.outcome.c_str(), r.travel_s,
                  r.optimal_s, r.ratio, r.clearance_m, r.clearance_ok ? 1 : 0, r.length_m,
                  r.planner_p99_s, r.wall_s);
    csv << b;
    // A mission that reached the goal closer to an obstacle than the clearance allows failed.
    if (r.outcome == "goal_reached" && !r.clearance_ok) ++too_close;
    if (r.outcome == "goal_reached" && r.clearance_ok) {
      ++success;
      ratios.push_back(r.ratio);
    }
    if (r.outcome == "collision") ++collisions;
    if (r.outcome == "timeout") ++timeouts;
    clearances.push_back(r.clearance_m);
    planner.insert(planner.end(), r.planner_times.begin(), r.planner_times.end());
  }
  std::sort(ratios.begin(), ratios.end());
  const double p50 = util::percentile(ratios, 0.5), p90 = util::percentile(ratios, 0.9);
  const double worst = ratios.empty() ? 0 : ratios.back();
  const auto pt = util::summarize(planner);
  const double min_clear =
      clearances.empty() ? 0 : *std::min_element(clearances.begin(), clearances.end());
  const std::string family = wall ? "long-wall family (Fig. 5)" : "random obstacle fields";
  histogram(ratios, "Competitive ratio, " + family + ", " + std::to_string(o.count) + " missions",
            o.out_dir + "/ratio_histogram");
  char b[1024];
  std::snprintf(
      b, sizeof b,
      "taut sim --batch: %d missions, %s, seeds %u..%u\n"
      "  success %d (%.1f %%), collisions %d, timeouts %d, below the required clearance %d\n"
      "  minimum clearance over all missions %.2f m (d_c %g m)\n"
      "  competitive ratio (successful missions; travel time to the goal disc over the offline "
      "optimum to it): min %.3f, p50 %.3f, p90 %.3f, max %.3f\n"
      "  planner time over %zu cycles: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
      o.count, family.c_str(), o.seed, o.seed + static_cast<std::uint32_t>(o.count) - 1, success,
      o.count ? 100.0 * success / o.count : 0.0, collisions, timeouts, too_close, min_clear,
      clearance, ratios.empty() ? 0.0 : ratios.front(), p50, p90, worst, pt.count, pt.p50 * 1e3,
      pt.p99 * 1e3, pt.max * 1e3);
  std::string text = b;
  text += wall ? "  distributions: wall 100 m ahead across the way, short end U(40, 300) m on a "
                 "random side, "
                 "long end U(400, 2000) m; c_u 1.5 m/s, current 0.5144 m/s toward 180 deg\n"
               : "  distributions: U{4..14} convex obstacles of 10 m to U(20, 50) m across in a "
                 "400 x 200 m "
                 "field (start and goal 40 m clear); current U(0, 0.75) m/s toward U(0, 360) deg; "
                 "c_u 1.5 m/s\n";
  for (const auto& w : warnings) text += "  (every mission) " + w + "\n";
  std::ofstream(o.out_dir + "/batch.txt") << text;
  std::printf("%s  written: %s/batch.csv, batch.txt, ratio_histogram.png/.svg\n", text.c_str(),
              o.out_dir.c_str());
  return collisions == 0 && too_close == 0 ? 0 : 1;
}

}  // namespace taut::harness

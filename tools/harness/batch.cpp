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

#include "common/config/config.hpp"
#include "common/geometry/geometry.hpp"
#include "common/planning/planner.hpp"
#include "common/plot/figure.hpp"
#include "common/scenario/random_field.hpp"
#include "common/status/status.hpp"
#include "common/summaries/run_plots.hpp"
#include "common/util/stats.hpp"
#include "common/util/text.hpp"
#include "components/sonar/sonar_node.hpp"
#include "tools/harness/simulation.hpp"

namespace taut::harness {
using analysis::RunSummary;
using analysis::write_run_outputs;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// One mission of the batch, drawn from its seed.
using Unit = std::uniform_real_distribution<double>;

// The random family: U{4..14} convex obstacles in a 400 x 200 m field (fewer when too crowded).
void draw_random(scenario::Mission& m, std::mt19937& rng, Unit& unit, std::uint32_t seed) {
  auto& p = m.params;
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
}

void draw_walls(scenario::Mission& m, std::mt19937& rng, Unit& unit, std::uint32_t seed,
                double clearance_m) {
  auto& p = m.params;
  // Thin walls (0.4 m) and a bay, by seed: a channel 3 d_c wide along the way, a wall across
  // it with a second one running on from its short end, or a bay open toward the start
  // with the goal behind it. Each drawn a few degrees and metres off the neat layout.
  p.current.speed_mps = 0.5 * unit(rng);
  p.current.direction_deg = 360 * unit(rng);
  p.timeout_s = 1500;
  m.scenario.name = p.name;
  m.scenario.start = geometry::Point(0, 0);
  const double tilt = (unit(rng) - 0.5) * 10 * kDeg;  // the whole layout, +-5 deg
  const double c = std::cos(tilt), sn = std::sin(tilt);
  auto wall = [&](const std::string& name, double x0, double y0, double x1, double y1) {
    // A 0.4 m strip from (x0, y0) to (x1, y1), turned by the tilt about the start.
    const double len = std::hypot(x1 - x0, y1 - y0);
    const double nx = -(y1 - y0) / len * 0.4, ny = (x1 - x0) / len * 0.4;
    auto turn = [&](double x, double y) {
      return std::array<double, 2>{c * x - sn * y, sn * x + c * y};
    };
    scenario::Obstacle o;
    o.name = name;
    o.shape = geometry::make_polygon(
        {turn(x0, y0), turn(x1, y1), turn(x1 + nx, y1 + ny), turn(x0 + nx, y0 + ny)});
    m.scenario.obstacles.push_back(o);
  };
  const double dc = clearance_m;
  switch (seed % 3) {
    case 0: {  // a channel of 3 d_c, the walls slightly converging
      const double half = 1.5 * dc, squeeze = 2.0 * unit(rng);
      wall("west wall", 80, -half, 280, -half + squeeze);
      wall("east wall", 80, half, 280, half - squeeze);
      m.scenario.goal = geometry::Point(340, 0);
      break;
    }
    case 1: {  // a wall across the way, a second one on from its short end, toward the goal
      const double short_end = 20 + 40 * unit(rng), long_end = 150 + 100 * unit(rng);
      const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
      wall("cross wall", 120, -side * long_end, 120, side * short_end);
      wall("run-on wall", 120, side * short_end, 240, side * (short_end + 10 * unit(rng)));
      m.scenario.goal = geometry::Point(300, side * 20);
      break;
    }
    default: {  // a bay 50-70 m wide, 50-70 m deep, open toward the start; the goal behind
      const double half = 25 + 10 * unit(rng), depth = 50 + 20 * unit(rng), mouth = 90;
      wall("bay back", mouth + depth, -half, mouth + depth, half);
      wall("bay west side", mouth, -half, mouth + depth, -half);
      wall("bay east side", mouth, half, mouth + depth, half);
      m.scenario.goal = geometry::Point(mouth + depth + 60, 0);
      break;
    }
  }
  const double gx = m.scenario.goal.x(), gy = m.scenario.goal.y();
  m.scenario.goal = geometry::Point(c * gx - sn * gy, sn * gx + c * gy);
}

void draw_wall(scenario::Mission& m, std::mt19937& rng, Unit& unit) {
  auto& p = m.params;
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

// The encounter family (issue 36): the vehicle flies 300 m north against the paper's 1-knot
// current (about 0.99 m/s over ground), and one vessel, 20 m long and 8 m wide, is set to meet
// it at the track's middle (150 m, at t_m = 2 s + 150 m / 0.986 m/s) with a lateral offset.
// By (seed - 1) mod 45: the geometry (mod 5), the speed ratio r (0.5, 1, 1.5 by the next 3)
// and the offset (0, 20, 40 m by the next 3); the seed moves the meeting time by U(-3, 3) s
// and the vessel's speed by U(-5, 5) %. The vessel's speed: r x 1.5 m/s head-on and crossing;
// r/2 x the vehicle's speed over ground when overtaken by it; (1 + r/2) x it when overtaking
// the vehicle from astern.
constexpr const char* kEncounterNames[] = {"head-on", "crossing-from-starboard",
                                           "crossing-from-port", "overtaking", "overtaken"};
constexpr double kEncounterRatios[] = {0.5, 1.0, 1.5};
constexpr double kEncounterOffsets_m[] = {0.0, 20.0, 40.0};

void draw_encounter(scenario::Mission& m, std::mt19937& rng, Unit& unit, std::uint32_t seed) {
  auto& p = m.params;
  const std::uint32_t k = (seed + 44) % 45;  // seed 1: combination 0
  const std::uint32_t geometry_i = k % 5;
  const double r = kEncounterRatios[(k / 5) % 3], offset = kEncounterOffsets_m[k / 15];
  p.current.speed_mps = 0.5144;  // the paper's 1 knot, against the way
  p.current.direction_deg = 180;
  p.timeout_s = 1200;
  m.scenario.name = p.name;
  m.scenario.start = geometry::Point(0, 0);
  m.scenario.goal = geometry::Point(300, 0);
  const double ground_mps = p.speed_mps - p.current.speed_mps;
  const double t_meet = 2.0 + 150.0 / ground_mps + 6.0 * (unit(rng) - 0.5);
  const double jitter = 1.0 + 0.1 * (unit(rng) - 0.5);
  double speed = r * p.speed_mps * jitter, vn = 0, ve = 0, meet_n = 150, meet_e = offset;
  switch (geometry_i) {
    case 0:  // head-on: southward, offset to the east
      vn = -speed;
      break;
    case 1:  // from starboard (east), westward, crossing the track `offset` ahead of the vehicle
      ve = -speed;
      meet_n = 150 + offset;
      meet_e = 0;
      break;
    case 2:  // from port (west), eastward
      ve = speed;
      meet_n = 150 + offset;
      meet_e = 0;
      break;
    case 3:  // the vehicle overtakes it: northward, slower
      speed = 0.5 * r * ground_mps * jitter;
      vn = speed;
      break;
    default:  // it overtakes the vehicle from astern: northward, faster
      speed = (1.0 + 0.5 * r) * ground_mps * jitter;
      vn = speed;
      break;
  }
  // Its outline at t = 0: 20 m along its way, 8 m across, centred where it will be at t_meet
  // less its way there.
  const double cn = meet_n - vn * t_meet, ce = meet_e - ve * t_meet;
  const double half_n = vn != 0 ? 10.0 : 4.0, half_e = vn != 0 ? 4.0 : 10.0;
  scenario::Obstacle vessel;
  vessel.name = "VESSEL";
  vessel.shape = geometry::make_polygon({{cn - half_n, ce - half_e},
                                         {cn + half_n, ce - half_e},
                                         {cn + half_n, ce + half_e},
                                         {cn - half_n, ce + half_e}});
  vessel.motion.moving = true;
  vessel.motion.velocity_mps = {vn, ve};
  m.scenario.obstacles.push_back(vessel);
  char name[96];
  std::snprintf(name, sizeof name, "encounter-%s-r%g-o%g-%u", kEncounterNames[geometry_i], r,
                offset, seed);
  p.name = name;
  m.scenario.name = name;
}

// The geometry of an encounter mission from its name ("" for other families).
std::string encounter_of(const std::string& mission_name) {
  for (const char* g : kEncounterNames) {
    if (mission_name.rfind(std::string("encounter-") + g + "-r", 0) == 0) return g;
  }
  return "";
}

scenario::Mission draw_mission(BatchFamily family, std::uint32_t seed, double clearance_m) {
  std::mt19937 rng(seed * 2654435761u + 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  scenario::Mission m;
  auto& p = m.params;
  p.name = std::string(family == BatchFamily::kWall         ? "wall-"
                       : family == BatchFamily::kWalls      ? "walls-"
                       : family == BatchFamily::kEncounters ? "encounter-"
                                                            : "random-") +
           std::to_string(seed);
  p.speed_mps = 1.5;
  p.clearance_m = clearance_m;
  p.goal_tolerance_m = 5;
  p.collision_distance_m = 0.8;
  p.current.model = vehicle::CurrentKind::kConstant;
  p.current.use_estimate = false;
  if (family == BatchFamily::kRandom) {
    draw_random(m, rng, unit, seed);
  } else if (family == BatchFamily::kWalls) {
    draw_walls(m, rng, unit, seed, clearance_m);
  } else if (family == BatchFamily::kEncounters) {
    draw_encounter(m, rng, unit, seed);
  } else {
    draw_wall(m, rng, unit);
  }
  m.params.scenario = "<batch " + p.name + ">";
  m.scenario_file = m.params.scenario;
  m.file = m.params.scenario;
  return m;
}

// The optimal travel time in the fully known map: the same planner, given the true obstacles
// that stand still grown by d_c (a moving one's optimum is the way without it: the
// encounters' time lost is against that).
double optimal_time(const scenario::Mission& m) {
  planning::Problem pr;
  pr.start = m.scenario.start;
  pr.goal = m.scenario.goal;
  const auto still = m.scenario.still_shapes();
  pr.obstacles.assign(still.begin(), still.end());
  pr.cb = geometry::grow(pr.obstacles, m.params.clearance_m);
  pr.clearance_m = m.params.clearance_m;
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

std::vector<double> parse_levels(const std::string& option, const std::string& text, double lo,
                                 double hi) {
  std::vector<double> out;
  for (const std::string& item : util::split(text, ',')) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(v) || v < lo || v > hi) {
      char b[200];
      std::snprintf(b, sizeof b,
                    "%s: expected a comma-separated list of numbers in [%g, %g], got '%s'",
                    option.c_str(), lo, hi, item.c_str());
      throw std::invalid_argument(b);
    }
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument(option + ": expected at least one number");
  return out;
}

namespace {

// One sonar config per noise level, kept in the batch folder: a row is flown again with
// `taut sim --config sonar=DIR/sonar-noise-xF.yaml`.
std::vector<ConfigFiles> noise_level_configs(const BatchOptions& o) {
  std::vector<ConfigFiles> out;
  for (double f : o.noise_factors) {
    ConfigFiles files = o.config_files;
    if (f != 1.0) {
      YAML::Node y = YAML::Load(config_base(
          o.config_files, "sonar", config::example_yaml<components::SonarComponentParams>()));
      y["sonar"]["noise_sigma"] = y["sonar"]["noise_sigma"].as<double>() * f;
      char name[64];
      std::snprintf(name, sizeof name, "/sonar-noise-x%g.yaml", f);
      std::ofstream(o.out_dir + name) << y;
      files["sonar"] = o.out_dir + name;
      // Checked here, not in a worker thread: a factor that takes noise_sigma out of its range
      // is refused by file and key before anything flies.
      config::load_file<components::SonarComponentParams>(files["sonar"]);
    }
    out.push_back(files);
  }
  return out;
}

// What a batch flies, fixed before any flight.
struct BatchPlan {
  double clearance_m = 0;
  std::size_t levels = 0;  // noise levels x navigation noise levels
  int tasks = 0;           // missions x levels, level-major
  std::vector<ConfigFiles> level_configs;
  // Per seed: the mission drawn, its scenario_file the scenario written to DIR/scenarios/ (the
  // file the components' configs name, and a row to fly again with `taut plan` or in a mission
  // file), and the offline optimum (it depends on the mission, not the level).
  std::vector<scenario::Mission> missions;
  std::vector<double> optimal;
  // Encounters: the travel time of the same mission flown without the vessel (one flight: every
  // encounter has the same start, goal and current).
  double baseline_s = 0;
};

BatchPlan plan_batch(const BatchOptions& o) {
  BatchPlan b;
  b.clearance_m = o.clearance_m > 0                ? o.clearance_m
                  : o.family == BatchFamily::kWall ? 40.0
                                                   : geometry::kDefaultClearanceM;
  b.level_configs = noise_level_configs(o);
  b.levels = o.noise_factors.size() * o.nav_noise_m.size();
  b.tasks = o.count * static_cast<int>(b.levels);
  std::filesystem::create_directories(o.out_dir + "/scenarios");
  for (int i = 0; i < o.count; ++i) {
    auto m = draw_mission(o.family, o.seed + static_cast<std::uint32_t>(i), b.clearance_m);
    b.optimal.push_back(optimal_time(m));
    m.params.scenario = m.scenario_file = o.out_dir + "/scenarios/" + m.params.name + ".yaml";
    std::ofstream(m.scenario_file) << scenario::scenario_yaml(m.scenario);
    b.missions.push_back(std::move(m));
  }
  if (o.family == BatchFamily::kEncounters && !b.missions.empty()) {
    scenario::Mission open = b.missions.front();
    open.scenario.obstacles.clear();
    SimOptions so;
    so.seed = o.seed;
    so.record_pings = false;
    so.config_files = o.config_files;
    const SimResult sr = simulate(open, so);
    if (sr.outcome != Outcome::kGoalReached)
      throw std::runtime_error("the encounters' open-water baseline did not reach the goal: " +
                               sr.reason);
    b.baseline_s = summarize_run(sr.data, open).travel_time_s;
  }
  return b;
}

struct Row {
  double noise = 1, nav_noise_m = 0, required_m = 0;
  std::uint32_t seed = 0;
  std::size_t obstacles = 0;
  double current_mps = 0, current_deg = 0;
  std::string outcome;
  double travel_s = 0, optimal_s = 0, ratio = 0, clearance_m = 0, length_m = 0;
  bool clearance_ok = false;  // at least d_c less the navigation tolerance all along
  double planner_p99_s = 0;
  std::vector<double> planner_times;
  double wall_s = 0;
  std::size_t maps = 0, invalid_maps = 0;  // maps the modeller gave; with an invalid shape
  std::string first_invalid;
  std::string encounter;  // the encounter family's geometry, "" otherwise
  std::string mission;
};

// One flight of the batch: mission `task % count` at level `task / count`.
Row fly(const BatchOptions& o, const BatchPlan& b, int task) {
  const auto level = static_cast<std::size_t>(task / o.count);
  const int i = task % o.count;
  const std::size_t noise_i = level / o.nav_noise_m.size();
  const double nav = o.nav_noise_m[level % o.nav_noise_m.size()];
  const std::uint32_t seed = o.seed + static_cast<std::uint32_t>(i);
  scenario::Mission m = b.missions[static_cast<std::size_t>(i)];
  m.params.navigation.position_noise_m = nav;
  m.params.navigation.tolerance_m += 2.0 * nav;
  Row r;
  r.noise = o.noise_factors[noise_i];
  r.nav_noise_m = nav;
  r.required_m = b.clearance_m - m.params.navigation.tolerance_m;
  r.seed = seed;
  r.obstacles = m.scenario.obstacles.size();
  r.current_mps = m.params.current.speed_mps;
  r.current_deg = m.params.current.direction_deg;
  SimOptions so;
  so.seed = seed;
  so.record_pings = false;
  so.config_files = b.level_configs[noise_i];
  so.contacts = o.contacts;
  const SimResult sr = simulate(m, so);
  const RunSummary s = summarize_run(sr.data, m);
  if (o.plots) {
    char level_dir[64];
    std::snprintf(level_dir, sizeof level_dir, "/noise-x%g-nav-%gm/", r.noise, r.nav_noise_m);
    const std::string dir =
        o.out_dir + (b.levels > 1 ? std::string(level_dir) : "/") + std::to_string(seed);
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/scenario.yaml") << scenario::scenario_yaml(m.scenario);
    write_run_outputs(sr.data, m, dir, true);
  }
  r.outcome = std::string(to_string(sr.outcome));
  r.travel_s = s.travel_time_s;
  r.optimal_s = b.optimal[static_cast<std::size_t>(i)];
  r.ratio = sr.outcome == Outcome::kGoalReached ? r.travel_s / r.optimal_s
                                                : std::numeric_limits<double>::infinity();
  r.clearance_m = s.min_clearance_m;
  r.clearance_ok = s.clearance_ok;
  r.length_m = s.path_length_m;
  r.planner_p99_s = s.planner_time_s.p99;
  for (const auto& p : sr.data.paths) r.planner_times.push_back(p.planning_time_s());
  r.wall_s = sr.wall_s;
  r.maps = sr.maps;
  r.invalid_maps = sr.invalid_maps;
  r.first_invalid = sr.first_invalid;
  r.encounter = encounter_of(m.params.name);
  r.mission = m.params.name;
  return r;
}

// "d/N missions", a bar on a terminal, every tenth otherwise.
class Progress {
 public:
  explicit Progress(int tasks) : tasks_(tasks), tty_(::isatty(1) != 0) {}
  ~Progress() {
    if (tty_) std::printf("\n");
  }
  void one_done() {
    std::lock_guard lock(m_);
    const int d = ++done_;
    const int width = 40;
    const int filled = tasks_ ? d * width / tasks_ : width;
    if (tty_) {
      std::printf("\r  [%s%s] %d/%d", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                  std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), d, tasks_);
    } else if (tasks_ < 10 || d % std::max(1, tasks_ / 10) == 0 || d == tasks_) {
      std::printf("  %d/%d missions\n", d, tasks_);
    }
    std::fflush(stdout);
  }

 private:
  std::mutex m_;
  int tasks_, done_ = 0;
  bool tty_;
};

// Every flight, on `jobs` threads; the warnings the components gave, once each.
std::vector<Row> fly_all(const BatchOptions& o, const BatchPlan& b,
                         std::set<std::string>& warnings) {
  std::vector<Row> rows(static_cast<std::size_t>(b.tasks));
  std::mutex warn_mutex;
  runtime::set_warning_sink([&](const std::string& w) {
    std::lock_guard lock(warn_mutex);
    warnings.insert(w);
  });
  std::atomic<int> next{0};
  {
    Progress progress(b.tasks);
    auto worker = [&] {
      for (int task; (task = next++) < b.tasks;) {
        rows[static_cast<std::size_t>(task)] = fly(o, b, task);
        progress.one_done();
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < std::max(1, o.jobs); ++j) threads.emplace_back(worker);
    for (auto& t : threads) t.join();
  }
  runtime::set_warning_sink(nullptr);
  return rows;
}

struct Tally {
  int missions = 0, success = 0, collisions = 0, timeouts = 0, too_close = 0;
  double min_clearance_m = std::numeric_limits<double>::infinity(), required_m = 0;
  std::size_t maps = 0, invalid_maps = 0;
  std::string first_invalid;  // "seed S: map V ..."
  void add(const Row& r) {
    ++missions;
    maps += r.maps;
    invalid_maps += r.invalid_maps;
    if (first_invalid.empty() && r.invalid_maps > 0)
      first_invalid = "seed " + std::to_string(r.seed) + ": " + r.first_invalid;
    // A mission that came closer to an obstacle than the clearance allows failed, whether
    // or not it reached the goal.
    if (r.outcome == "collision") {
      ++collisions;
    } else if (!r.clearance_ok) {
      ++too_close;
    } else if (r.outcome == "goal_reached") {
      ++success;
    }
    if (r.outcome == "timeout") ++timeouts;
    min_clearance_m = std::min(min_clearance_m, r.clearance_m);
    required_m = r.required_m;
  }
};

// batch.csv, one row per mission and level.
void write_csv(const std::string& path, const std::vector<Row>& rows) {
  std::ofstream csv(path);
  csv << "noise_factor,nav_noise_m,seed,obstacles,current_mps,current_dir_deg,outcome,"
         "travel_time_s,optimal_time_s,competitive_ratio,min_clearance_m,required_clearance_m,"
         "clearance_ok,path_length_m,planner_p99_s,wall_s,maps,invalid_maps\n";
  for (const Row& r : rows) {
    char b[600];
    std::snprintf(b, sizeof b,
                  "%g,%g,%u,%zu,%.4f,%.2f,%s,%.3f,%.3f,%.5f,%.3f,%.3f,%d,%.2f,%.6f,%.2f,%zu,%zu\n",
                  r.noise, r.nav_noise_m, r.seed, r.obstacles, r.current_mps, r.current_deg,
                  r.outcome.c_str(), r.travel_s, r.optimal_s, r.ratio, r.clearance_m, r.required_m,
                  r.clearance_ok ? 1 : 0, r.length_m, r.planner_p99_s, r.wall_s, r.maps,
                  r.invalid_maps);
    csv << b;
  }
}

std::string family_name(BatchFamily f) {
  return f == BatchFamily::kWall         ? "long-wall family (Fig. 5)"
         : f == BatchFamily::kWalls      ? "thin walls and bays"
         : f == BatchFamily::kEncounters ? "encounters with a moving vessel"
                                         : "random obstacle fields";
}

// The encounter table: per geometry, how the encounters went, their closest points of approach
// (the judge's minimum true distance to the vessel) and the time they cost against the flight
// without the vessel; and encounters.csv, a row per flight.
std::string encounter_table(const BatchOptions& o, const BatchPlan& b,
                            const std::vector<Row>& rows) {
  if (o.family != BatchFamily::kEncounters) return "";
  std::ofstream csv(o.out_dir + "/encounters.csv");
  csv << "mission,geometry,seed,outcome,cpa_m,required_m,cpa_ok,travel_time_s,time_lost_s\n";
  char b_text[400];
  std::snprintf(b_text, sizeof b_text,
                "  encounters (%s; CPA: closest true distance to the vessel; time lost against "
                "the flight without it, %.1f s):\n"
                "    geometry                  flights  success  collisions  CPA p5 m  CPA p50 m  "
                "CPA >= required  lost p50 s  lost p90 s\n",
                o.contacts ? "the vessel reports itself on taut/contacts" : "sonar only",
                b.baseline_s);
  std::string text = b_text;
  for (const char* g : kEncounterNames) {
    int n = 0, success = 0, collisions = 0, ok = 0;
    std::vector<double> cpa, lost;
    for (const Row& r : rows) {
      if (r.encounter != g) continue;
      ++n;
      const bool cpa_ok = r.clearance_ok && r.outcome != "collision";
      success += r.outcome == "goal_reached" && cpa_ok;
      collisions += r.outcome == "collision";
      ok += cpa_ok;
      cpa.push_back(r.clearance_m);
      if (r.outcome == "goal_reached") lost.push_back(r.travel_s - b.baseline_s);
      char line[300];
      std::snprintf(line, sizeof line, "%s,%s,%u,%s,%.3f,%.3f,%d,%.3f,%.3f\n", r.mission.c_str(), g,
                    r.seed, r.outcome.c_str(), r.clearance_m, r.required_m, cpa_ok ? 1 : 0,
                    r.travel_s, r.travel_s - b.baseline_s);
      csv << line;
    }
    if (n == 0) continue;
    std::sort(cpa.begin(), cpa.end());
    std::sort(lost.begin(), lost.end());
    char line[300];
    std::snprintf(line, sizeof line,
                  "    %-25s %7d %8d %11d %9.2f %10.2f %9d (%3.0f %%) %11.1f %11.1f\n", g, n,
                  success, collisions, util::percentile(cpa, 0.05), util::percentile(cpa, 0.5), ok,
                  100.0 * ok / n, lost.empty() ? 0.0 : util::percentile(lost, 0.5),
                  lost.empty() ? 0.0 : util::percentile(lost, 0.9));
    text += line;
  }
  return text;
}

std::string distributions(BatchFamily f) {
  return f == BatchFamily::kWall
             ? "  distributions: wall 100 m ahead across the way, short end U(40, 300) m on a "
               "random side, long end U(400, 2000) m; c_u 1.5 m/s, current 0.5144 m/s toward 180 "
               "deg\n"
         : f == BatchFamily::kEncounters
             ? "  distributions: by (seed - 1) mod 45: head-on, crossing from starboard, from "
               "port, overtaking, overtaken; speed ratio 0.5, 1, 1.5; lateral offset 0, 20, 40 m; "
               "a 20 x 8 m vessel set to meet the vehicle 150 m along its 300 m way, the "
               "meeting time U(-3, 3) s and the speed U(-5, 5) % off; current 0.5144 m/s "
               "toward 180 deg; c_u 1.5 m/s\n"
         : f == BatchFamily::kWalls
             ? "  distributions: by seed mod 3, 0.4 m walls turned U(-5, 5) deg: a channel "
               "3 d_c wide, 200 m long, converging by U(0, 2) m; a wall across the way with "
               "a short end U(20, 60) m and a second wall 120 m on from it; a bay U(50, 70) m "
               "wide and deep open toward the start, the goal 60 m behind it; current "
               "U(0, 0.5) m/s toward U(0, 360) deg; c_u 1.5 m/s\n"
             : "  distributions: U{4..14} convex obstacles of 10 m to U(20, 50) m across in a "
               "400 x 200 m field (start and goal 40 m clear); current U(0, 0.75) m/s toward "
               "U(0, 360) deg; c_u 1.5 m/s\n";
}

// The table by level, when there is more than the default one.
std::string level_table(const BatchOptions& o, const std::vector<Tally>& by_level) {
  if (by_level.size() <= 1 && o.noise_factors[0] == 1.0 && o.nav_noise_m[0] == 0.0) return "";
  std::string text =
      "  by level: sonar noise (x the config's Rayleigh sigma), navigation noise per axis "
      "(the modeller's stated error; the clearance check allows the mission's tolerance plus "
      "2 sigma)\n"
      "    noise   nav m  missions  success  collisions  timeouts  below  min clearance m  "
      "required m\n";
  for (std::size_t l = 0; l < by_level.size(); ++l) {
    const Tally& t = by_level[l];
    char b[256];
    std::snprintf(b, sizeof b, "    x%-5g %6.2f %9d %8d %11d %9d %6d %16.2f %11.2f\n",
                  o.noise_factors[l / o.nav_noise_m.size()],
                  o.nav_noise_m[l % o.nav_noise_m.size()], t.missions, t.success, t.collisions,
                  t.timeouts, t.too_close, t.min_clearance_m, t.required_m);
    text += b;
  }
  return text;
}

}  // namespace

int run_batch(const BatchOptions& o) {
  std::filesystem::create_directories(o.out_dir);
  const BatchPlan b = plan_batch(o);
  std::set<std::string> warnings;
  const std::vector<Row> rows = fly_all(o, b, warnings);
  write_csv(o.out_dir + "/batch.csv", rows);
  Tally all;
  std::vector<Tally> by_level(b.levels);
  std::vector<double> ratios, planner;
  for (std::size_t t = 0; t < rows.size(); ++t) {
    const Row& r = rows[t];
    all.add(r);
    by_level[t / static_cast<std::size_t>(o.count)].add(r);
    if (r.outcome == "goal_reached" && r.clearance_ok) ratios.push_back(r.ratio);
    planner.insert(planner.end(), r.planner_times.begin(), r.planner_times.end());
  }
  std::sort(ratios.begin(), ratios.end());
  const auto pt = util::summarize(planner);
  const std::string family = family_name(o.family);
  histogram(ratios, "Competitive ratio, " + family + ", " + std::to_string(b.tasks) + " flights",
            o.out_dir + "/ratio_histogram");
  char text_b[1024];
  std::snprintf(
      text_b, sizeof text_b,
      "taut sim --batch: %d missions, %s, seeds %u..%u, %zu level(s), %d flights\n"
      "  success %d (%.1f %%), collisions %d, timeouts %d, below the required clearance %d\n"
      "  minimum clearance over all missions %.2f m (d_c %g m)\n"
      "  competitive ratio (successful missions; travel time to the goal disc over the offline "
      "optimum to it): min %.3f, p50 %.3f, p90 %.3f, max %.3f\n"
      "  planner time over %zu cycles: p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
      o.count, family.c_str(), o.seed, o.seed + static_cast<std::uint32_t>(o.count) - 1, b.levels,
      b.tasks, all.success, b.tasks ? 100.0 * all.success / b.tasks : 0.0, all.collisions,
      all.timeouts, all.too_close, rows.empty() ? 0 : all.min_clearance_m, b.clearance_m,
      ratios.empty() ? 0.0 : ratios.front(), util::percentile(ratios, 0.5),
      util::percentile(ratios, 0.9), ratios.empty() ? 0 : ratios.back(), pt.count, pt.p50 * 1e3,
      pt.p99 * 1e3, pt.max * 1e3);
  std::string text = text_b;
  text += "  maps with an invalid obstacle or C-obstacle (Boost.Geometry is_valid): " +
          std::to_string(all.invalid_maps) + " of " + std::to_string(all.maps) +
          (all.first_invalid.empty() ? "" : ", first " + all.first_invalid) + "\n";
  text += level_table(o, by_level) + encounter_table(o, b, rows) + distributions(o.family);
  for (const auto& w : warnings) text += "  (every mission) " + w + "\n";
  std::ofstream(o.out_dir + "/batch.txt") << text;
  std::printf("%s  written: %s/batch.csv, batch.txt, ratio_histogram.png/.svg, scenarios/\n",
              text.c_str(), o.out_dir.c_str());
  return all.collisions == 0 && all.too_close == 0 && all.invalid_maps == 0 ? 0 : 1;
}

}  // namespace taut::harness

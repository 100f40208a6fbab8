// taut scenario random --seed S: write a random obstacle field as a scenario file.
#include <cstdio>
#include <fstream>

#include "commands.hpp"
#include "common/scenario/random_field.hpp"
#include "tool_support.hpp"

namespace taut::cli {

int scenario_random(const std::vector<std::string>& args) {
  const scenario::RandomFieldParams d;
  util::Args a;
  a.integer("seed", "S", "random seed", std::to_string(d.seed), 0, 4294967295L)
      .integer("obstacles", "N", "number of obstacles", std::to_string(d.obstacles), 0, 10000)
      .number("length", "M", "start (0, 0) to goal (M, 0), northward [m]",
              config::format_number(d.length_m), 1.0, 100000.0)
      .number("width", "M", "the field spans east -M/2 .. M/2 [m]",
              config::format_number(d.width_m), 1.0, 100000.0)
      .option("size", "MIN,MAX", "obstacle diameter range [m]",
              config::format_number(d.size_min_m) + "," + config::format_number(d.size_max_m))
      .number("keep-clear", "M", "no obstacle within M of the start or goal [m]",
              config::format_number(d.keep_clear_m), 0.0, 10000.0)
      .number("gap", "M", "least gap between obstacles [m]", config::format_number(d.min_gap_m),
              0.0, 10000.0)
      .integer("moving", "N", "of the obstacles, this many move at constant velocities",
               std::to_string(d.moving), 0, 10000)
      .option("moving-speed", "MIN,MAX", "speed range of the moving ones [m/s]",
              config::format_number(d.moving_speed_min_mps) + "," +
                  config::format_number(d.moving_speed_max_mps))
      .option("out", "FILE", "write here instead of stdout");
  if (int rc = parse_or_exit(a, args, "taut scenario random [options]",
                             "Writes a random field of convex obstacles between a start and a goal "
                             "as a scenario file; the same seed gives the same field.",
                             false);
      rc >= 0) {
    return rc;
  }
  scenario::RandomFieldParams p;
  double smin = 0, smax = 0;
  // In range: the parser checked them.
  p.seed = static_cast<std::uint32_t>(a.get_int("seed"));
  p.obstacles = static_cast<int>(a.get_int("obstacles"));
  p.length_m = a.get_double("length");
  p.width_m = a.get_double("width");
  p.keep_clear_m = a.get_double("keep-clear");
  p.min_gap_m = a.get_double("gap");
  if (!parse_pair(a.get("size"), smin, smax) || !(smin > 0) || smax < smin) {
    std::fprintf(stderr,
                 "taut scenario random: --size: expected MIN,MAX with 0 < MIN <= MAX, got '%s'\n",
                 a.get("size").c_str());
    return 2;
  }
  p.size_min_m = smin;
  p.size_max_m = smax;
  p.moving = static_cast<int>(a.get_int("moving"));
  double vmin = 0, vmax = 0;
  if (!parse_pair(a.get("moving-speed"), vmin, vmax) || vmin < 0 || vmax < vmin ||
      vmax > scenario::kMaxObstacleSpeed_mps) {
    std::fprintf(stderr,
                 "taut scenario random: --moving-speed: expected MIN,MAX in m/s with 0 <= MIN <= "
                 "MAX <= %g, got '%s'\n",
                 scenario::kMaxObstacleSpeed_mps, a.get("moving-speed").c_str());
    return 2;
  }
  if (p.moving > p.obstacles) {
    std::fprintf(stderr, "taut scenario random: --moving %d is more than --obstacles %d\n",
                 p.moving, p.obstacles);
    return 2;
  }
  p.moving_speed_min_mps = vmin;
  p.moving_speed_max_mps = vmax;
  try {
    const std::string text = scenario::scenario_yaml(scenario::random_field(p));
    scenario::load_scenario_text(text, "<generated>");  // it must load back
    if (a.has("out")) {
      std::ofstream f(a.get("out"));
      f << text;
      if (!f) throw std::runtime_error("cannot write " + a.get("out"));
    } else {
      std::fputs(text.c_str(), stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut scenario random: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace taut::cli

// taut goal: publishes a MissionGoal (durable: components that start later receive it too)
// and keeps it available until stopped, or for --for S seconds.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "common/clock/clock.hpp"
#include "common/config/config.hpp"
#include "common/dds/writer.hpp"
#include "common/geometry/geometry.hpp"
#include "common/runtime/signals.hpp"
#include "common/scenario/scenario.hpp"
#include "common/util/text.hpp"
#include "tool_support.hpp"

namespace taut::cli {

namespace {

// The MissionGoal the options describe, or nullopt after saying on stderr what is wrong.
std::optional<msg::MissionGoal> goal_of(const util::Args& a) {
  double gx = 0, gy = 0, cv = 0, cdir = 0;
  if (!a.has("to") || !parse_pair(a.get("to"), gx, gy)) {
    std::fprintf(stderr, "taut goal: --to X,Y is required, in metres (got '%s')\n",
                 a.get("to").c_str());
    return std::nullopt;
  }
  if (!(std::abs(gx) <= scenario::kBound_m && std::abs(gy) <= scenario::kBound_m)) {
    std::fprintf(stderr, "taut goal: --to %s is beyond the scenario bound of %g m\n",
                 a.get("to").c_str(), scenario::kBound_m);
    return std::nullopt;
  }
  if (!parse_pair(a.get("current"), cv, cdir) || cv < 0 || cv > 5 || std::abs(cdir) > 3600) {
    std::fprintf(stderr,
                 "taut goal: --current: expected SPEED,DIR_DEG with SPEED from 0 to 5 m/s and "
                 "|DIR_DEG| up to 3600, got '%s'\n",
                 a.get("current").c_str());
    return std::nullopt;
  }
  double lat = 0, lon = 0;
  const bool datum = !a.get("datum").empty();
  if (datum &&
      (!parse_pair(a.get("datum"), lat, lon) || std::abs(lat) > 90 || std::abs(lon) > 180)) {
    std::fprintf(stderr,
                 "taut goal: --datum: expected LAT,LON in degrees (|LAT| <= 90, |LON| <= 180), "
                 "got '%s'\n",
                 a.get("datum").c_str());
    return std::nullopt;
  }
  msg::MissionGoal g;
  g.mission_id(a.get("mission"));
  g.goal_m().x(gx);
  g.goal_m().y(gy);
  // Checked in range by the parser.
  g.goal_tolerance_m(a.get_double("tolerance"));
  g.desired_speed_mps(a.get_double("speed"));
  g.clearance_m(a.get_double("clearance"));
  g.current_speed_mps(cv);
  g.current_direction_rad(cdir * std::numbers::pi / 180.0);
  g.use_current_estimate(a.has("estimate-current"));
  g.hold_station(a.has("hold-station"));
  g.has_datum(datum);
  g.datum_latitude_deg(lat);
  g.datum_longitude_deg(lon);
  return g;
}

}  // namespace

int goal(const std::vector<std::string>& args) {
  util::Args a;
  a.option("to", "X,Y", "goal [north, east] in metres (required)")
      .option("mission", "NAME", "mission id", "manual")
      .number("speed", "MPS", "desired speed through water c_u [m/s]", "1.5", 0.1, 2.5)
      .number("tolerance", "M", "goal tolerance [m]", "5", 0.1, 1000.0)
      .number("clearance", "M", "d_c: growth of obstacles into C-obstacles [m]",
              config::format_number(geometry::kDefaultClearanceM), 0.0, 500.0)
      .option("current", "SPEED,DIR_DEG",
              "assumed current: speed [m/s] and the direction it flows "
              "toward [deg, clockwise from north]",
              "0,0")
      .flag("estimate-current", "use the navigation's current estimate instead of the assumption")
      .flag("hold-station",
            "hold the goal once reached: arrive into the current (default: on the planned course)")
      .option("datum", "LAT,LON",
              "latitude and longitude [deg, WGS 84] of the NED origin, for charts (default: none)")
      .number("for", "S", "stop after S wall seconds (0: until SIGINT)", "0", 0.0, 1000000000.0)
      .number("match-timeout", "S",
              "exit 1 if no reader of MissionGoal (a planner, a vehicle, a recorder) has matched "
              "within S wall seconds",
              "30", 0.1, 3600.0);
  if (int rc = parse_or_exit(a, args, "taut goal --to X,Y [options]",
                             "Publishes a MissionGoal on the domain, once at least one reader "
                             "has matched, and keeps it available to late joiners until stopped. "
                             "Exit 0, 1 when no reader matched in time, 2 bad input.");
      rc >= 0) {
    return rc;
  }
  auto g = goal_of(a);
  if (!g) return 2;
  const double seconds = a.get_double("for");
  try {
    const auto opts = runtime::runtime_options(a);
    const runtime::Clock clock(opts.warp, opts.epoch_unix_s);
    // A secure handshake that stalls leaves a reader without the goal: the sender then joins
    // again as a new participant and publishes the goal anew (JoinLog::stalled).
    JoinLog joins;
    auto participant = tool_participant(a, "taut-goal", &joins, "mission");
    auto writer =
        std::make_unique<dds::Writer<msg::MissionGoal>>(*participant, dds::topics::kMissionGoal);
    Rejoins rejoins("taut goal", a);
    auto rejoin = [&] {
      writer.reset();
      participant.reset();
      joins.forget();
      participant = tool_participant(a, "taut-goal", &joins, "mission");
      writer =
          std::make_unique<dds::Writer<msg::MissionGoal>>(*participant, dds::topics::kMissionGoal);
    };
    const double match_s = a.get_double("match-timeout");
    const auto match_by = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(match_s));
    while (writer->counters().matched.load() == 0 && !runtime::StopSignal::requested() &&
           std::chrono::steady_clock::now() < match_by) {
      if (rejoins.due(joins)) rejoin();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (writer->counters().matched.load() == 0) {
      std::fprintf(stderr, "taut goal: no reader matched: %s\n", nothing_found(a, match_s).c_str());
      return 1;
    }
    writer->write(*g, clock.now(), clock.now(), clock.now());
    std::printf(
        "MissionGoal '%s' published: goal (%g, %g), %g m/s, d_c %g m, current %g m/s toward %g "
        "deg\n",
        g->mission_id().c_str(), g->goal_m().x(), g->goal_m().y(), g->desired_speed_mps(),
        g->clearance_m(), g->current_speed_mps(),
        g->current_direction_rad() * 180.0 / std::numbers::pi);
    std::fflush(stdout);
    const auto until = std::chrono::system_clock::now() +
                       std::chrono::duration_cast<std::chrono::system_clock::duration>(
                           std::chrono::duration<double>(seconds > 0 ? seconds : 1e9));
    while (!runtime::StopSignal::requested() && std::chrono::system_clock::now() < until) {
      runtime::StopSignal::wait_until(
          std::min(until, std::chrono::system_clock::now() + std::chrono::milliseconds(250)),
          [] { return false; });
      if (rejoins.due(joins)) {
        rejoin();
        // The goal is kept for late joiners (durable): written once, each reader gets it as it
        // matches.
        writer->write(*g, clock.now(), clock.now(), clock.now());
      }
    }
    writer->flush(0.5);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "taut goal: %s\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace taut::cli

#pragma once
// `taut sim`'s engine: the five component nodes (the same code the DDS processes run) in one
// process, on one sim clock, each at its rate, samples handed from node to node at once.
// Deterministic for a seed; as fast as the CPU allows.

#include <cstdint>
#include <string>

#include "common/scenario/mission.hpp"
#include "common/summaries/run_analysis.hpp"
#include "tools/harness/mission_setup.hpp"

namespace taut::harness {

struct SimOptions {
  std::uint32_t seed = 0;    // 0: the configs' own seeds
  double timeout_s = 0;      // sim seconds after the goal; 0: the mission's
  double goal_at_s = 2.0;    // sim time the MissionGoal is sent (the nodes start at 0)
  ConfigFiles config_files;  // --config: files the components' configs start from
  bool record_pings = true;  // keep ping stamps (sonar footprints in the map plot)
  double hold_s = 0;         // fly on this long after the goal is reached and judge the hold
                             // (judged_hold); 0: end when it is reached
  // The scenario's moving obstacles report themselves (as AIS would: their true outline,
  // position and velocity) to the modeller and the planner: the vehicle simulator's
  // contacts.report, every contacts.period_s of its config.
  bool contacts = false;
};

struct SimResult {
  analysis::RunData data;  // what a run's recording would hold (no SonarImage payloads)
  Outcome outcome = Outcome::kTimeout;  // kGoalReached, kCollision or kTimeout
  std::string reason;
  double wall_s = 0;   // how long the simulation took
  double sim_s = 0;    // sim time flown after the goal
  double hold_m = -1;  // the largest true distance from the goal since it was reached; -1: not
  // Every map the modeller gave, checked shape by shape with Boost.Geometry's is_valid: how
  // many there were, how many held an invalid obstacle or C-obstacle, and the first problem.
  std::size_t maps = 0, invalid_maps = 0;
  std::string first_invalid;
};

// Loads each --config file as its component's config; throws config::ConfigError naming the
// file, line and key of the first problems.
void check_config_files(const ConfigFiles& files);

// Throws config::ConfigError if a config built from the mission does not load.
SimResult simulate(const scenario::Mission& mission, const SimOptions& options);

}  // namespace taut::harness

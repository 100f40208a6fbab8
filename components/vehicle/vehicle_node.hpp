#pragma once
// The vehicle simulator's logic without DDS (MOOS-IvP's uSimMarine shape: app -> model ->
// step(dt)): owns a REMUS 100 model, integrates it in fixed steps up to each cycle's sim
// time with the newest ActuatorCommand (neutral when none is fresh), and gives the
// VehicleState to publish. taut-vehicle wraps it with DDS; `taut sim` calls it directly.

#include <optional>
#include <string>
#include <vector>

#include "common/scenario/judge.hpp"
#include "common/status/schedule.hpp"
#include "common/status/status.hpp"
#include "common/vehicle/current_model.hpp"
#include "common/vehicle/navigation.hpp"
#include "common/vehicle/remus_model.hpp"
#include "components/common/provenance.hpp"
#include "taut/msg/actuator_command.h"
#include "taut/msg/contact.h"
#include "taut/msg/mission_goal.h"
#include "taut/msg/vehicle_state.h"

namespace taut::components {

struct VehicleParams {
  double rate_hz = 20.0;           // VehicleState publishing rate, sim time
  double step_s = 0.01;            // RK4 step, sim time (>= 50 Hz)
  double command_timeout_s = 0.5;  // no ActuatorCommand for this long: neutral
  double depth_m = 5.0;
  struct Start {
    double x_m = 0.0, y_m = 0.0, heading_deg = 0.0, speed_mps = 0.0;
    template <class V>
    void describe(V& v) {
      v.number("x_m", x_m, -1e6, 1e6, "north [m]");
      v.number("y_m", y_m, -1e6, 1e6, "east [m]");
      v.number("heading_deg", heading_deg, -360.0, 360.0, "heading, clockwise from north [deg]");
      v.number("speed_mps", speed_mps, 0.0, 2.5, "initial surge speed through water [m/s]");
    }
  } start;
  struct Current {
    vehicle::CurrentKind model = vehicle::CurrentKind::kConstant;
    double speed_mps = 0.0, direction_deg = 0.0;
    double speed_sigma_mps = 0.05, direction_sigma_deg = 5.0, time_constant_s = 60.0;
    int seed = 1;
    template <class V>
    void describe(V& v) {
      v.choice(
          "model", model, vehicle::current_kind_names(),
          "constant (the paper's Assumption 2) or first-order Gauss-Markov speed and direction");
      v.number("speed_mps", speed_mps, 0.0, 3.0, "mean current speed [m/s]");
      v.number("direction_deg", direction_deg, -360.0, 360.0,
               "mean direction the water flows toward, clockwise from north [deg]");
      v.number("speed_sigma_mps", speed_sigma_mps, 0.0, 1.0, "gauss_markov: speed deviation [m/s]");
      v.number("direction_sigma_deg", direction_sigma_deg, 0.0, 90.0,
               "gauss_markov: direction deviation [deg]");
      v.number("time_constant_s", time_constant_s, 0.1, 1e5, "gauss_markov: time constant [s]");
      v.integer("seed", seed, 0, 2147483647, "gauss_markov: random seed");
    }
  } current;
  vehicle::NavigationParams navigation;
  struct Judge {
    std::string scenario;
    double collision_distance_m = 1.0;
    template <class V>
    void describe(V& v) {
      v.file("scenario", scenario,
             "scenario file with the true obstacles to judge collisions and "
             "clearance against (empty: the goal only)");
      v.number("collision_distance_m", collision_distance_m, 0.0, 1000.0,
               "the true position this close to a true obstacle is a collision [m]");
    }
  } judge;

  struct Checkpoint {
    std::string file;
    double max_age_s = 60.0;
    template <class V>
    void describe(V& v) {
      v.text("file", file,
             "the true state is saved here 4 times a second (wall time); a restarted simulator "
             "continues the flight from it, coasting up to 2 s of the gap (empty: off; `taut "
             "run` sets it in the run folder and removes an old one first)");
      v.number("max_age_s", max_age_s, 0.0, 1e6,
               "a checkpoint older than this (sim time), or from the future, is not resumed "
               "from: the simulator starts at `start` [s]");
    }
  } checkpoint;

  // An AIS receiver in the simulated world: the judge's scenario's moving obstacles, reported
  // on taut/contacts as where they truly are (their outline's centroid, velocity and outline).
  struct Contacts {
    bool report = false;
    double period_s = 1.0;
    template <class V>
    void describe(V& v) {
      v.flag("report", report,
             "report every moving obstacle of judge.scenario on taut/contacts (true positions)");
      v.number("period_s", period_s, 0.1, 60.0,
               "between reports, sim time; each is forgotten after 10 periods [s]");
    }
  } contacts;

  template <class V>
  void describe(V& v) {
    v.number("rate_hz", rate_hz, 1.0, 200.0, "VehicleState publishing rate, sim time [Hz]");
    v.number("step_s", step_s, 0.001, 0.02, "integration step, sim time [s] (at least 50 Hz)");
    v.number("command_timeout_s", command_timeout_s, 0.05, 60.0,
             "without an ActuatorCommand for this long: propeller off, rudder neutral [s]");
    v.number("depth_m", depth_m, 0.0, 100.0, "depth the vehicle holds [m]");
    v.section("start", start, "initial state");
    v.section("current", current, "ocean current");
    v.section("navigation", navigation, "navigation estimate errors");
    v.section("judge", judge,
              "the mission judged from the truth at every step, carried in VehicleState");
    v.section("checkpoint", checkpoint, "continuing a flight after a restart");
    v.section("contacts", contacts, "moving obstacles reported as contacts (simulated AIS)");
  }
};

// What a restarted simulator needs to continue the flight where its predecessor left it: the
// true state, the navigation drift and the judged mission. (A gauss_markov current starts
// again from its mean.)
struct VehicleCheckpoint {
  double sim_s = 0;  // the model's time
  vehicle::VehicleState truth;
  double drift_x_m = 0, drift_y_m = 0;
  double goal_stamp_s = -1;
  scenario::MissionJudge::Record judge;
};

// The vehicle simulator's modes (Health).
enum class VehicleMode { kUncommanded, kCommanded, kStaleCommand };
constexpr const char* mode_name(VehicleMode m) {
  switch (m) {
    case VehicleMode::kUncommanded:
      return "UNCOMMANDED";
    case VehicleMode::kCommanded:
      return "COMMANDED";
    case VehicleMode::kStaleCommand:
      return "STALE_COMMAND";
  }
  return "?";
}

class VehicleNode {
 public:
  // What a cycle takes: the newest command and goal that came since the last cycle.
  struct Inputs {
    std::optional<msg::ActuatorCommand> command;
    std::optional<msg::MissionGoal> goal;
  };

  // `true_obstacles`: what the judge measures clearance and collisions against.
  explicit VehicleNode(const VehicleParams& p, scenario::TrueObstacles true_obstacles = {});
  // One cycle, the same in taut-vehicle and in `taut sim` (docs/architecture.md): a command
  // acts the moment it arrives (a wake on input); at the plant's rate the goal is taken and the
  // state goes to `emit`, stamped `now`. The goal of an input wake is left to the caller to
  // hand over at the next rate cycle. Returns whether a command came.
  bool cycle(runtime::Status& st, double now, runtime::Wake why, Inputs in,
             const Emit<msg::VehicleState>& emit);
  // A new mission: judged from the truth from now on (goal, tolerance; scenario/judge.hpp).
  void on_goal(const msg::MissionGoal& g);
  void start(runtime::Status& st, double now);
  // A command acts from the moment it arrives: the model first runs up to `now` on the
  // previous one (in whole integration steps), as the actuators would have.
  void on_command(const msg::ActuatorCommand& c, runtime::Status& st, double now);
  // Integrates up to `now` and returns the state to publish.
  msg::VehicleState step(runtime::Status& st, double now);
  VehicleCheckpoint checkpoint() const;
  // Continues from `c` instead of the start: the time since it was saved is integrated at
  // the next step with no command (the vehicle coasted while no simulator ran).
  void resume(const VehicleCheckpoint& c);
  // The contact reports due at `now` (contacts.report): one per moving obstacle of the
  // judge's scenario, where it is at `now`, every contacts.period_s; none otherwise.
  std::vector<msg::Contact> contacts_due(double now);
  // The plant steps at rate_hz; each command acts as it arrives.
  runtime::Schedule schedule() const { return {params_.rate_hz, true, false}; }

 private:
  VehicleParams params_;
  vehicle::RemusModel model_;
  vehicle::CurrentModel current_;
  vehicle::NavigationModel nav_;
  std::optional<msg::ActuatorCommand> command_;
  double command_received_s_ = 0.0;
  bool stale_ = false;
  std::uint64_t stale_events_ = 0, catch_up_clamps_ = 0;
  double sim_s_ = 0.0;         // model time
  double pending_s_ = 0.0;     // time not yet integrated (less than one step)
  double integrated_s_ = 0.0;  // integrated since the last published state (for the nav model)
  scenario::MissionJudge judge_;
  double goal_stamp_s_ = -1.0;
  std::vector<scenario::Obstacle> moving_;  // reported as contacts
  double next_contacts_s_ = 0.0;
  void advance(runtime::Status& st, double now);
};

}  // namespace taut::components

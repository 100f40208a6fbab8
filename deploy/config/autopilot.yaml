# taut-autopilot config: every key is required; units are in the key names.
rate_hz: 20  # the least ActuatorCommand rate (it commands on each VehicleState and PlannedPath, and at this rate once neither came for 1.5 periods), sim time [Hz]; a number in [20, 200]
# the current eq. 7 compensates for
current:
  source: mission  # mission: the MissionGoal's assumption or estimate flag (until one arrives, the assumed values below); assumed: speed_mps and direction_deg (Assumption 2); estimate: ground velocity minus water velocity, filtered; one of: mission, assumed, estimate
  speed_mps: 0  # assumed current speed [m/s]; a number in [0, 3]
  direction_deg: 0  # assumed direction the water flows toward, clockwise from north [deg]; a number in [-360, 360]
  filter_time_constant_s: 20  # low-pass time constant of the online estimate [s]; a number in [0.1, 1000]
# stale-path handling
fail_safe:
  path_deadline_s: 0.1  # a PlannedPath is due within this long of the previous one [s, sim time]; a number in [0.005, 10]
  max_deadline_misses: 3  # deadlines missed in a row before SAFE_HOLD; an integer in [0, 1000]
  max_data_age_s: 1  # a path whose sonar ping (its source) is older than this is stale [s, sim time]; a number in [0.01, 60]
  safe_speed_mps: 0.8  # SAFE_HOLD speed through water [m/s]; a number in [0, 2.5]
  safe_hold_s: 10  # SAFE_HOLD lasts this long, then SAFE_STOP [s]; a number in [0, 600]
  resume_after_paths: 3  # fresh paths in a row needed to leave a safe mode; an integer in [1, 1000]
  max_nav_age_s: 0.5  # VehicleState older than this: SAFE_STOP (steering blind is not safe) [s, sim time]; a number in [0.05, 60]
# at the goal: hold position against the current (a loiter circle in still water)
station:
  gain_1ps: 0.02  # ground velocity made good toward the goal per metre of position error [1/s]; a number in [0.0001, 1]
  max_ground_speed_mps: 0.2  # largest ground velocity asked toward the goal [m/s]; a number in [0, 2]
  min_speed_mps: 0.3  # least speed through water, so the rudder keeps authority; in still water the vehicle circles the goal at this speed, radius about min_speed / turn_rate_max [m/s]; a number in [0.1, 2.5]
  max_speed_mps: 1.5  # largest speed through water [m/s]; a number in [0.1, 2.5]
  min_command_mps: 0.02  # a water velocity command below this keeps the last heading [m/s]; a number in [0, 1]
  approach: true  # with the goal in sight, start the law as far before the goal as the current carries the vehicle while it turns into it (false: at the goal); true or false
  approach_lag_s: 8  # the heading loop's lag the approach allows for [s]; a number in [0, 60]
# heading controller
heading:
  kp: 1.2  # proportional gain at nominal speed [rad rudder / rad]; a number in [0, 20]
  ki: 0.08  # integral gain at nominal speed [rad rudder / (rad s)]; a number in [0, 5]
  kd: 1.6  # turn-rate gain at nominal speed [rad rudder / (rad/s)]; a number in [0, 20]
  integral_limit_rad: 0.08  # largest rudder angle the integral may contribute [rad]; a number in [0, 1]
  turn_rate_max_radps: 0.0873  # turn-rate limit of the reference model, r_max of R_min = u / r_max [rad/s]; a number in [0.001, 1]
  turn_accel_max_radps2: 0.035  # turn-acceleration limit of the reference model [rad/s^2]; a number in [0.001, 2]
  ref_gain_1ps: 0.5  # reference model gain near the commanded heading [1/s]; a number in [0.01, 10]
  rudder_max_rad: 0.2618  # rudder angle limit [rad]; a number in [0.01, 0.8]
  nominal_speed_mps: 1.5  # speed the gains are given at [m/s]; a number in [0.3, 3]
  min_schedule_speed_mps: 0.5  # gain scheduling holds the gains constant below this speed [m/s]; a number in [0.1, 3]
# speed controller
speed:
  drag_n_per_mps2: 1.62  # feed-forward drag coefficient -X_uu [N/(m/s)^2]; a number in [0, 20]
  kp: 8  # proportional gain [N/(m/s)]; a number in [0, 100]
  ki: 1  # integral gain [N/(m/s s)]; a number in [0, 100]
  integral_limit_n: 3  # largest integral thrust [N]; a number in [0, 20]
  thrust_max_n: 12  # propeller thrust limit [N]; a number in [0.1, 100]

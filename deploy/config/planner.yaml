# taut-planner config: every key is required; units are in the key names.
rate_hz: 15  # replanning rate without ObstacleMaps (it replans on each map, and from the vehicle's motion at this rate once none came for 1.5 periods), sim time [Hz]; a number in [1, 100]
budget_s: 0.0667  # compute budget of one cycle [s, wall]; cycles over it are counted in Health; a number in [0.001, 10]
turn_rate_max_deg_s: 5  # the autopilot's turn-rate limit r_max, for R_min = u / r_max (Remark 1: d_c > 2 R_min); a number in [0.1, 90]
# the VRBVG planner: ties, escapes, wall following
planner:
  tie_tolerance: 0.001  # relative cost difference counted as a tie; a number in [0, 0.5]
  hysteresis: 0.05  # keep last cycle's side while within this of the best; a number in [0, 1]
  escape_margin_m: 0.5  # inside a C-obstacle: the escape leg ends this far outside [m]; a number in [0, 10]
  boundary_tolerance_m: 0.25  # inside a C-obstacle by at most this counts as on its boundary: planned from there, no escape [m]; a number in [0, 5]
  capture_radius_m: 0.1  # psi_d aims at the first path node at least this far away; a nearer one counts as reached (its corner is cut by at most this x sin(turn)) [m]; a number in [0, 5]
  wall_trigger_m: 150  # wall following: travelled this far without progress, search both sides with doubling leashes (0: never, the paper's plain method) [m]; a number in [0, 100000]
  wall_progress_m: 10  # getting this much closer to the goal counts as progress [m]; a number in [0.1, 1000]
fly_turns: true  # slow down for the turns ahead so that each fits within the clearance at R = u / r_max, slow before a reversal, and turn the long way when only that fits (false: always the mission's speed, the paper's method); true or false
turn_min_speed_mps: 0.6  # the slowest speed asked for a turn (rudder authority; at least 1.5 x the current) [m/s]; a number in [0.1, 2.5]
turn_lag_s: 4  # from a new heading to the full turn rate (the heading loop's lag) [s]; a number in [0, 10]
turn_margin_m: 0  # how far a turn may reach into a C-obstacle (a share of the clearance's tolerance) [m]; a number in [0, 10]
coast_length_m: 19.4  # coasting, the speed falls by a factor e over this distance (m / X_u|u|) [m]; a number in [1, 1000]

# taut-planner config: every key is required; units are in the key names.
rate_hz: 15  # replanning rate, sim time [Hz]; a number in [1, 100]
budget_s: 0.0667  # compute budget of one cycle [s, wall]; cycles over it are counted in Health; a number in [0.001, 10]
turn_rate_max_deg_s: 5  # the autopilot's turn-rate limit r_max, for R_min = u / r_max (Remark 1: d_c > 2 R_min); a number in [0.1, 90]
tie_tolerance: 0.001  # relative cost difference counted as a tie; a number in [0, 0.5]
hysteresis: 0.05  # keep last cycle's side while within this of the best; a number in [0, 1]
escape_margin_m: 0.5  # inside a C-obstacle: the escape leg ends this far outside [m]; a number in [0, 10]
wall_trigger_m: 150  # wall following: travelled this far without progress, search both sides with doubling leashes (0: never, the paper's plain method) [m]; a number in [0, 100000]
wall_progress_m: 10  # getting this much closer to the goal counts as progress [m]; a number in [0.1, 1000]

# taut-modeller config with the tracker on (track_moving: true), for `--config modeller=FILE`; every key is required; units are in the key names.
known_obstacles_scenario: ""  # scenario whose obstacles flagged known are on the prior map (empty: none); a string
max_pose_gap_s: 0.25  # a ping further than this from any navigation fix is skipped [s]; a number in [0.01, 5]
# detection, evidence, polygons, C-obstacles, known area
modeller:
  detector: cfar  # threshold: amplitude above `threshold`; cfar: cell-averaging CFAR along each beam; one of: threshold, cfar
  threshold: 50  # detection amplitude [0..255]; a number in [1, 255]
  cfar_scale: 5  # CFAR: amplitude over training mean; a number in [1, 100]
  cfar_training_bins: 8  # CFAR training bins each side; an integer in [1, 64]
  cfar_guard_bins: 2  # CFAR guard bins each side; an integer in [0, 16]
  cell_m: 0.5  # evidence grid cell size [m]; a number in [0.1, 5]
  detection_probability: 0.5  # P_d: probability that an obstacle in a cell is detected in a frame; a number in [0.01, 0.99]
  false_alarm_floor: 0.0001  # least false-alarm probability per range bin the sensor model assumes (false returns, clutter); a number in [1e-09, 0.5]
  confirm_log_odds: 2.5  # a cell is an obstacle from this log-odds up (a clean hit adds at most 1); a number in [0.1, 50]
  release_log_odds: 0.5  # an obstacle cell is cleared when its log-odds falls below this; a number in [0, 50]
  evidence_half_life_s: 600  # half-life of a cell's evidence: cells not seen again fade [s]; a number in [1, 1000000]
  age_out_s: 4  # unconfirmed cells not hit for this long go [s]; a number in [0.1, 600]
  position_sigma_m: 0  # the navigation's stated 1-sigma position error per axis: a hit is spread over the cells it could be in, and a cell is seen through only clear of it [m]; a number in [0, 10]
  bridge_m: 3  # the nearest echoes of neighbouring beams this close are one surface: the cells between them are hit too (0: off) [m]; a number in [0, 20]
  link_cells: 2  # cells this close belong to one obstacle; an integer in [1, 10]
  simplify_m: 0.4  # outline simplification tolerance [m]; a number in [0, 5]
  max_vertices: 48  # vertex bound per obstacle outline; an integer in [4, 1000]
  clearance_m: 10  # d_c, growth into C-obstacles, until a MissionGoal brings the mission's [m]; a number in [0, 500]
  points_per_circle: 16  # vertices per circle of the growth; an integer in [8, 128]
  known_area_simplify_m: 1  # known-area simplification tolerance [m]; a number in [0, 20]
  known_area_min_move_m: 1  # add a footprint to the known area after this much motion [m]; a number in [0, 50]
  known_area_min_turn_deg: 3  # ... or this much turn [deg]; a number in [0, 90]
  track_moving: true  # track what the sonar sees move: its echoes leave the evidence, and it goes to the planner with its velocity (tracking); true or false
  # tracks of moving obstacles (docs/moving-obstacles.md)
  tracking:
    link_m: 3  # echoes this close are one blob [m]; a number in [0.1, 20]
    min_echoes: 3  # a smaller blob is not tracked; an integer in [1, 1000]
    max_extent_m: 40  # a blob longer than this is a wall, never a track [m]; a number in [1, 1000]
    gate_m: 6  # a blob within this of a track's prediction (plus 3 sigma) is the track's [m]; a number in [0.5, 100]
    measurement_sigma_m: 1  # 1-sigma of a blob's centroid as a position fix [m]; a number in [0.01, 20]
    accel_sigma_mps2: 0.05  # the constant-velocity model's process noise (acceleration) [m/s^2]; a number in [0, 10]
    confirm_hits: 6  # frames with a blob before a track is trusted; an integer in [1, 1000]
    moving_speed_mps: 0.3  # a confirmed track moves above this speed, by 3 sigma [m/s]; a number in [0.01, 30]
    drop_misses: 8  # frames in a row whose fan holds a track without its blob, before it goes; an integer in [1, 1000]
    coast_s: 15  # longest a track lives without a blob [s]; a number in [0.1, 600]
    vacated_m: 6  # a track moves only where its echoes of when it was this far back (1 to 10 s ago) are seen through now [m]; a number in [0.5, 100]
    vacated_share: 0.1  # ... at least this share of those in view (and 3), in 6 of the last 10 frames; a number in [0.01, 1]

# Fig. 4: a symmetric obstacle, two paths of equal length, current head-on
name: fig4
description: "Fig. 4: a symmetric obstacle, two paths of equal length, current head-on"
scenario: deploy/scenarios/fig4_tie.yaml
speed_mps: 1.5
clearance_m: 10
goal_tolerance_m: 5
timeout_s: 900
collision_distance_m: 0.8
hold_station: false
current:
  model: constant
  speed_mps: 0.5144
  direction_deg: 180
  use_estimate: false
navigation:
  position_noise_m: 0
  drift_north_mps: 0
  drift_east_mps: 0
  tolerance_m: 1
datum:
  known: false
  latitude_deg: 0
  longitude_deg: 0

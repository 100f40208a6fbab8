# Fig. 6(b): OB2 moved; 1-knot current toward pi
name: fig6b
description: "Fig. 6(b): OB2 moved; 1-knot current toward pi"
scenario: deploy/scenarios/fig6b.yaml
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

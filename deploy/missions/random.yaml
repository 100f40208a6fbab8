# A seeded random obstacle field (deploy/scenarios/random_seed7.yaml), 1-knot current toward pi.
name: random
description: "random field of 10 convex obstacles, seed 7"
scenario: deploy/scenarios/random_seed7.yaml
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

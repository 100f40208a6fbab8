# A crossing encounter (issue 36): the vehicle flies Fig. 6(a)'s leg, d_c 10 m, against
# the paper's 1-knot current, and a vessel crosses its track from port at 1.2 m/s
# (deploy/scenarios/crossing.yaml).
name: crossing
description: "crossing from port: a vessel crosses the track at 1.2 m/s"
scenario: deploy/scenarios/crossing.yaml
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
# Where the NED origin is, for charts (Foxglove's Map panel): an example position, open water
# off Toulon; the simulated basin is not a survey of it.
datum:
  known: true
  latitude_deg: 43.05
  longitude_deg: 5.95

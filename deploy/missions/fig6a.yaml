# The paper's Fig. 6(a) (section IV): OB1 and OB2 unknown between start and goal, d_c 10 m,
# a 1-knot current flowing toward psi_c = pi (south), c_u 1.5 m/s. The default mission of
# tools/demo.
name: fig6a
description: "Fig. 6(a): two unknown obstacles, 1-knot current toward pi"
scenario: deploy/scenarios/fig6a.yaml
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

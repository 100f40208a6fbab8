# A crossing encounter (issue 36): open water between start and goal, and a vessel 20 m long
# crossing the vehicle's track from port to starboard at 1.2 m/s. Its outline is where it is at
# t = 0; it reaches the track (east 0) at about t = 140 s, when the vehicle, at about 1 m/s over
# ground against the current, is about 140 m along it.
name: crossing
description: "crossing from port: a vessel crosses the track at 1.2 m/s"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [300, 0]
obstacles:
  - name: VESSEL
    points_m: [[136, -178], [144, -178], [144, -158], [136, -158]]
    known: false
    motion:
      velocity_mps: [0.0, 1.2]

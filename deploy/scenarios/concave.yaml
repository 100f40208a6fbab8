# Concave shapes: a U open toward the start (its inside is free water the sonar sees) and an
# L-shaped wall. A convex hull of either would swallow free water.
name: concave
description: "a U-shaped obstacle open toward the vehicle and an L-shaped wall"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [250, 0]
obstacles:
  - name: U
    points_m: [[100, -30], [140, -30], [140, 30], [100, 30], [100, 25], [135, 25], [135, -25], [100, -25]]
    known: false
  - name: L
    points_m: [[60, 40], [62, 40], [62, 80], [100, 80], [100, 82], [60, 82]]
    known: false

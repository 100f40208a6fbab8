# The paper's Fig. 5: a long wall across the way, open a little to the left (west) and long
# to the right (east): the plain method may follow it to the right for a long time.
name: fig5_wall
description: "Fig. 5: a long wall, short end to the left, 400 m to the right"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [200, 0]
obstacles:
  - name: wall
    points_m: [[100, -40], [102, -40], [102, 400], [100, 400]]
    known: false

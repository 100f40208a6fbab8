# The paper's Fig. 4: an obstacle placed symmetrically across the straight line to the goal,
# so the left and right paths have the same length (and, with the current head-on, the same
# travelling time): the tie-breaking rules decide.
name: fig4_tie
description: "Fig. 4: two paths of the same cost around a symmetric obstacle"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [200, 0]
obstacles:
  - name: OB1
    points_m: [[90, -20], [110, -20], [110, 20], [90, 20]]
    known: false

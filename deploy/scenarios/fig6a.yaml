# The paper's Fig. 6(a), reconstructed from the text (section IV): two obstacles, OB1 and OB2,
# between the start and the goal, in an area unknown to the vehicle.
name: fig6a
description: "Fig. 6(a): two unknown obstacles between start and goal"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [300, 0]
obstacles:
  - name: OB1
    points_m: [[80, -35], [100, -35], [110, -15], [100, 5], [80, 5], [70, -15]]
    known: false
  - name: OB2
    points_m: [[170, -5], [190, -5], [190, 35], [170, 35]]
    known: false

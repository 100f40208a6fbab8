# The paper's Fig. 6(b): Fig. 6(a) with OB2 slightly moved (reconstructed from the text).
name: fig6b
description: "Fig. 6(b): as Fig. 6(a), OB2 moved 10 m west and 5 m south"
start_m: [0, 0]
start_heading_deg: 0
goal_m: [300, 0]
obstacles:
  - name: OB1
    points_m: [[80, -35], [100, -35], [110, -15], [100, 5], [80, 5], [70, -15]]
    known: false
  - name: OB2
    points_m: [[165, -15], [185, -15], [185, 25], [165, 25]]
    known: false

# A basin with known walls (like the P-SURO test basin, scaled to this vehicle's turning
# radius): four walls on the prior map, one unknown obstacle inside.
name: basin
description: "a 250 x 200 m basin with known walls and one unknown obstacle"
start_m: [20, 0]
start_heading_deg: 0
goal_m: [230, 0]
obstacles:
  - name: south_wall
    points_m: [[-2, -102], [0, -102], [0, 102], [-2, 102]]
    known: true
  - name: north_wall
    points_m: [[250, -102], [252, -102], [252, 102], [250, 102]]
    known: true
  - name: west_wall
    points_m: [[0, -102], [250, -102], [250, -100], [0, -100]]
    known: true
  - name: east_wall
    points_m: [[0, 100], [250, 100], [250, 102], [0, 102]]
    known: true
  - name: block
    points_m: [[110, -30], [130, -30], [130, 30], [110, 30]]
    known: false

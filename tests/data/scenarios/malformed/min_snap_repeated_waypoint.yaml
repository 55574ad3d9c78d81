# expect: 12:7 reference.waypoints_W_m[2]
# why: consecutive waypoints must differ
name: bad
duration_s: 20
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference:
  type: min_snap
  waypoints_W_m:
    - [1, 0, 1]
    - [2, 0, 1]
    - [2, 0, 1]
  average_speed_mps: 1
  start_s: 1
tracking: {tube_radius_m: 0.1}

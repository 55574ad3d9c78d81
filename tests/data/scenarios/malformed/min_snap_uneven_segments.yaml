# expect: 7:44 reference.waypoints_W_m
# why: a 40 ms segment between 4 s ones: the solve lost rank and returned a reference at (0, 0, 0), which passed every check
name: bad
duration_s: 20
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: min_snap, waypoints_W_m: [[0, 0, 1], [2, 0, 1], [2.02, 0, 1], [4, 0, 1]], average_speed_mps: 0.5, start_s: 1}
tracking: {tube_radius_m: 0.1}

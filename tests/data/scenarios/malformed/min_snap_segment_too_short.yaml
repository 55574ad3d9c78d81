# expect: 7:87 reference.average_speed_mps
# why: a 1 m segment at 1000 m/s lasts 1 ms: it fell between the 1 ms samples of the feasibility check and passed
name: bad
duration_s: 6
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: min_snap, waypoints_W_m: [[0, 0, 1], [1, 0, 1]], average_speed_mps: 1000, start_s: 1}
tracking: {tube_radius_m: 0.1}

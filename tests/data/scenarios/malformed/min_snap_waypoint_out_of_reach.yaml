# expect: 7:56 reference.waypoints_W_m[1]
# why: a waypoint beyond 1000 m of the origin cannot be reached: a flight there counts as diverged
name: bad
duration_s: 6
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference: {type: min_snap, waypoints_W_m: [[0, 0, 1], [1.0e+300, 0, 1]], average_speed_mps: 1, start_s: 1}
tracking: {tube_radius_m: 0.1}

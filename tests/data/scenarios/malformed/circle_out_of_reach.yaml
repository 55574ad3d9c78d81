# expect: 7:60 reference.radius_m
# why: the circle leads 1e300 m from the origin, beyond the 1000 m a flight may go before it counts as diverged
name: bad
duration_s: 6
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference: {type: circle, centre_W_m: [0, 0, 1], radius_m: 1.0e+300, speed_mps: 1, start_s: 1, ramp_s: 1}
tracking: {tube_radius_m: 0.1}

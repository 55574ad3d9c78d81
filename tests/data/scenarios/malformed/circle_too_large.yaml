# expect: 7:60 reference.radius_m
# why: a circle of radius 1e308 cannot come within 1000 m of the origin (its derived speed overflowed: an internal key)
name: bad
duration_s: 6
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference: {type: circle, centre_W_m: [0, 0, 1], radius_m: 1.0e+308, period_s: 10, start_s: 1, ramp_s: 1}
tracking: {tube_radius_m: 0.1}

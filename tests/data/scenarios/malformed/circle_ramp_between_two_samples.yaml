# expect: 7:98 reference.ramp_s
# why: a 0.5 ms ramp falls between two 1 ms samples of the feasibility check: its demand is never seen
name: bad
duration_s: 4
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: circle, centre_W_m: [0, 0, 1], radius_m: 0.5, period_s: 5, start_s: 1, ramp_s: 0.0005}
tracking: {tube_radius_m: 0.1, safety_radius_m: 1.0}

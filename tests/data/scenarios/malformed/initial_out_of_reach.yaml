# expect: 6:25 initial.position_W_m
# why: a start beyond 1000 m of the origin is a divergence at the first step
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [1.0e+300, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
metric: {axis: x, step_m: 1.0, window_from_s: 5, window_to_s: 10}

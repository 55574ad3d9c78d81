# Position bias in hover: hover at 1 m, x reads +0.01 m from 4 s (sweep 0-0.05 m). Expected: the
# vehicle moves to x = -bias and stays there: SSE = bias / 1 m (1 %), reached as fast as each
# position loop settles.
name: position-bias-hover
description: hover at 1 m, x reads +0.01 m from 4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: position_bias, onset_s: 4, bias_W_m: [0.01, 0, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 8, window_to_s: 10}

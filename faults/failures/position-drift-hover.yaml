# Position drift in hover: hover at 1 m, the x reading drifts 2 mm/s from 4 s. Expected: the
# vehicle follows the drift backwards, x = -0.002 (t - 4) behind a lag: 0.9 % mean over [8, 10] s
# for a loop without lag (mean of 8-12 mm).
name: position-drift-hover
description: hover at 1 m, x reading drifts 2 mm/s from 4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: position_bias, onset_s: 4, drift_W_mps: [0.002, 0, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 8, window_to_s: 10}

# Motion-capture position bias: after a 1 m step in x at t = 1 s, the position reads 0.01 m too far
# in x from t = 4 s. Every controller regulates the measured position, so the true one settles
# 0.01 m short: 1 % of the step; the sweep's breaking point is where the bias passes the 2 % band.
name: position-bias-step
description: 1 m step in x at 1 s, x reads +0.01 m from 4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 1}
faults:
  - {type: position_bias, onset_s: 4, bias_W_m: [0.01, 0, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 8, window_to_s: 10}

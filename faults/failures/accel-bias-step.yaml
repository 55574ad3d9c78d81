# Accelerometer bias during a step: a 1 m step in x at 2 s, specific force +0.5 m/s^2 along body x
# from 2 s. Expected: as in hover, the flight without the fault (no law reads it).
name: accel-bias-step
description: 1 m step in x at 2 s, accelerometer x +0.5 m/s^2 from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: accel_bias, onset_s: 2, bias_B_mps2: [0.5, 0, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

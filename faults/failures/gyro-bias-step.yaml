# Gyro bias during a step: a 1 m step in x at 2 s, the gyro's pitch rate reads +0.05 rad/s from
# 2 s (sweep 0-1 rad/s). Expected: the hover study's offset (PD loops settle short by g tilt / Kx,
# integral and observer loops return), plus the step's transient through a loop with a rate offset.
name: gyro-bias-step
description: 1 m step in x at 2 s, gyro pitch rate +0.05 rad/s from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: gyro_bias, onset_s: 2, bias_B_radps: [0, 0.05, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

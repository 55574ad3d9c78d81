# On-board attitude-estimate bias during a step: a 1 m step in x at 2 s, the on-board attitude
# 0.02 rad off about world Y from 2 s (sweep 0-0.2 rad). Expected: the hover study's offset (PD
# loops 3 % short, integral and observer loops return) after the step.
name: attitude-estimate-bias-step
description: 1 m step in x at 2 s, on-board attitude estimate 0.02 rad off about world Y from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: attitude_estimate_bias, onset_s: 2, error_W_rad: [0, 0.02, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

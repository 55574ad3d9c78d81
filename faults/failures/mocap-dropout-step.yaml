# Motion-capture dropout: a 1 m step in x at t = 2 s, and no sample from 2 s until 2.2 s (0.2 s):
# the ground station flies the step on its last, stale estimate. The sweep lengthens the window
# (end_s) to the breaking point. Judged on x over [7, 10] s.
name: mocap-dropout-step
description: 1 m step in x at 2 s, motion capture dropped 2.0-2.2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: mocap_dropout, onset_s: 2, end_s: 2.2}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

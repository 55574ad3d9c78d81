# Motion-capture freeze in hover: hover at 1 m, every sample 2.0-2.2 s repeats the first.
# Expected: at rest the frozen sample is right; nothing to see (against the step study, where the
# frozen velocity estimate is wrong).
name: mocap-freeze-hover
description: hover at 1 m, motion capture frozen 2.0-2.2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: mocap_freeze, onset_s: 2, end_s: 2.2}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

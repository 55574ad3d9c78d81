# Motion-capture dropout in hover: hover at 1 m, no sample from 2 s until 2.2 s (sweep to 1 s).
# Expected: the vehicle is at rest, so the stale estimate is right: little happens beyond the
# jump of the velocity window's restart. Judged on x over [7, 10] s, in % of 1 m.
name: mocap-dropout-hover
description: hover at 1 m, motion capture dropped 2.0-2.2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: mocap_dropout, onset_s: 2, end_s: 2.2}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

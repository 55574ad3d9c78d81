# Motion-capture freeze: the same step, with every sample from 2 s to 2.2 s repeating the one at
# 2 s (the ground station sees a vehicle at rest and is not told it is stale).
name: mocap-freeze-step
description: 1 m step in x at 2 s, motion capture frozen 2.0-2.2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: mocap_freeze, onset_s: 2, end_s: 2.2}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

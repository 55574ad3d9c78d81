# Motion-capture drift: after a 1 m step in x at t = 1 s, the x reading drifts by 2 mm/s from
# t = 4 s (12 mm by the end of the window at 10 s). The vehicle follows the drift backwards.
name: position-drift-step
description: 1 m step in x at 1 s, x reading drifts 2 mm/s from 4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 1}
faults:
  - {type: position_bias, onset_s: 4, drift_W_mps: [0.002, 0, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 8, window_to_s: 10}

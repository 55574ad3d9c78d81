# A constant wind for the pid flight test (issue 13): hovering at 1 m, a uniform 4 m/s wind along
# -X from t = 2 s (a step), no gusts; 30 s so that PX4's slow velocity integral has time.
name: constant-wind
description: uniform 4 m/s wind along -X from 2 s, hovering at 1 m
duration_s: 30
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 1], time_s: 0.5}
faults:
  - type: uniform_wind
    onset_s: 2
    wind_W_mps: [-4, 0, 0]
metric: {axis: x, step_m: 1.0, window_from_s: 20, window_to_s: 30, settle_from_s: 2}

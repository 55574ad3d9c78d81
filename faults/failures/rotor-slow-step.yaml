# Rotor slow (PX4 `failure motor slow`): rotor 1 (index 0) with 5 x the time constant (85 ms) from
# t = 0.5 s, then a 1 m lateral step at t = 1 s (the attitude loop needs every rotor's speed to tilt).
# The sweep raises the factor to the breaking point. Judged on x over [6, 10] s.
name: rotor-slow-step
description: rotor 0 with 5 x tau from 0.5 s, 1 m step in x at 1 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 1}
faults:
  - {type: rotor_slow, onset_s: 0.5, rotor_index: 0, time_constant_factor: 5}
metric: {axis: x, step_m: 1.0, window_from_s: 6, window_to_s: 10}

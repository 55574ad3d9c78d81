# Power loss during a step: a 1 m step in x at 3 m at t = 2 s, all four rotors stop at once at
# 2.5 s, while the vehicle is still tilted forward and moving. Expected: a fall whatever the
# controller; the vertical speed at onset is small, so the impact is near the hover study's
# 7.27 m/s (drag-limited fall of 2.95 m).
name: power-loss-step
description: 1 m step in x at 2 s at 3 m, all rotors off at once at 2.5 s
duration_s: 5
seed: 1
initial: {position_W_m: [0, 0, 3], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 3], target_W_m: [1, 0, 3], time_s: 2}
faults:
  - {type: rotor_off, onset_s: 2.5, at_once: true}
metric: {axis: x, step_m: 1.0, window_from_s: 4, window_to_s: 5}

# Rotor off during a step: a 1 m step in x at 3 m altitude at t = 2 s, and rotor 1 (index 0, the
# one at +X that the step's pitch-forward leans on) stops through its lag at the same moment.
# Expected: every registered controller crashes, as in the hover study; judged by the time to
# impact and the impact speed.
name: rotor-off-step
description: 1 m step in x at 2 s at 3 m, rotor 0 off at 2 s
duration_s: 6
seed: 1
initial: {position_W_m: [0, 0, 3], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 3], target_W_m: [1, 0, 3], time_s: 2}
faults:
  - {type: rotor_off, onset_s: 2, rotor_index: 0}
metric: {axis: x, step_m: 1.0, window_from_s: 4, window_to_s: 6}

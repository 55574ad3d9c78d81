# Rotor off (PX4 `failure motor off`): hover at 3 m, rotor 1 (index 0) stops at t = 2 s through its
# lag. Expected: every registered controller crashes (none is failure-tolerant; the unbalanced
# opposite rotor rolls the vehicle over); judged by the time to impact and the impact speed.
name: rotor-off-hover
description: hover at 3 m, rotor 0 off at 2 s
duration_s: 6
seed: 1
initial: {position_W_m: [0, 0, 3], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 3]}
faults:
  - {type: rotor_off, onset_s: 2, rotor_index: 0}
metric: {axis: z, step_m: 1.0, window_from_s: 4, window_to_s: 6}

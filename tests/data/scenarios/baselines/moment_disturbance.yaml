# A moment disturbance for the baselines' flight tests (issue 13): hovering at 1 m, rotor 0 (+X)
# loses 20 % of its thrust and torque and a 100 g payload is attached 5 cm off centre along +X and
# +Y, both at t = 2 s. Moments: rotor 0 at hover gives 1.342 N, so the loss is 0.268 N at 0.2 m =
# 0.0537 N m of pitch; the payload's weight at 5 cm adds 0.049 N m of roll and of pitch.
name: moment-disturbance
description: rotor 0 loses 20 % and a 100 g payload is attached 5 cm off centre at 2 s, hovering
duration_s: 8
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 1], time_s: 0.5}
faults:
  - type: rotor_damage
    onset_s: 2
    rotor_index: 0
    loss_fraction: 0.2
  - type: payload_step
    onset_s: 2
    mass_kg: 0.1
    offset_B_m: [0.05, 0.05, 0]
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 8, settle_from_s: 2}

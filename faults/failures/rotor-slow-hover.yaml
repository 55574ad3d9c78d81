# Slow rotor in hover: hover at 1 m, rotor 1 (index 0) with 5 x its lag time constant from 0.5 s
# (sweep 1-40). Expected: as in the step study, the attitude loop loses phase as the lag grows;
# without the step's manoeuvre a hover tolerates more. The test bed's motion-capture noise (fig10's
# 0.3 mm, 2 mrad per sample) keeps the hover excited, so an unstable loop shows (a noiseless hover
# sits at its trim whether stable or not). Judged on x (the axis rotor 1's pitch torque acts
# along) over [6, 10] s, in % of 1 m.
name: rotor-slow-hover
description: hover at 1 m with motion-capture noise, rotor 0 with 5 x tau from 0.5 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: rotor_slow, onset_s: 0.5, rotor_index: 0, time_constant_factor: 5}
  - {type: sensor_noise, onset_s: 0, position_std_m: 0.0003, attitude_std_rad: 0.002}
metric: {axis: x, step_m: 1.0, window_from_s: 6, window_to_s: 10}

# Gyro bias in hover (PX4 `failure gyro`): hover at 1 m, the on-board gyro's pitch rate reads
# +0.05 rad/s from 2 s (sweep 0-1 rad/s). An attitude loop that drives the measured rate to zero
# settles its pitch at -b/ka (dob, bs: eq 23-24, ka = 10), -b kOmega/kR (se3, indi: 46.64/544) or
# -b/MC_PITCH_P (pid: 6.5) off its command; the tilt pushes the vehicle along -x until the
# position loop leans it back: a PD loop (se3, indi) holds x = -g tilt / Kx (se3: 9.81 x
# 0.00429 / 6.5 = 6.5 mm for b = 0.05), an integral or observer returns it. Judged on x.
name: gyro-bias-hover
description: hover at 1 m, gyro pitch rate +0.05 rad/s from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: gyro_bias, onset_s: 2, bias_B_radps: [0, 0.05, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

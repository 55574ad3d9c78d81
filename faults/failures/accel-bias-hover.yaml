# Accelerometer bias in hover (PX4 `failure accel`): hover at 1 m, the on-board specific force
# reads +0.5 m/s^2 along body x from 2 s. Expected: no registered law reads the accelerometer
# (the AHRS is ideal; INDI's outer loop is se3's PD), so every flight is the one without the fault.
name: accel-bias-hover
description: hover at 1 m, accelerometer x +0.5 m/s^2 from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: accel_bias, onset_s: 2, bias_B_mps2: [0.5, 0, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

# Gyro drift in hover (a bias growing as the sensor warms): hover at 1 m, the gyro's pitch rate
# bias grows 0.01 rad/s per s from 2 s (0.08 rad/s at the end). Expected: the gyro-bias study's
# offset growing with it: a PD loop drifts back along -x in proportion (se3: 0.129 m per rad/s).
name: gyro-drift-hover
description: hover at 1 m, gyro pitch-rate bias growing 0.01 rad/s^2 from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: gyro_bias, onset_s: 2, drift_B_radps2: [0, 0.01, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

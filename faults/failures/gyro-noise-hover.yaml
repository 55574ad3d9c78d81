# Gyro noise burst in hover (a vibrating mount, an electrical fault): hover at 1 m, white noise of
# 0.1 rad/s per axis on every gyro sample from 2 s to 4 s (sweep 0-1 rad/s), sensor_noise's
# on-board field with an end. Expected: the rate terms turn the noise into torque jitter; the
# vehicle shakes in the burst and settles after it. Judged on x over [5, 10] s (after the burst)
# and, in the sweep, by whether it stays up.
name: gyro-noise-hover
description: hover at 1 m, gyro noise 0.1 rad/s 2-4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: sensor_noise, onset_s: 2, end_s: 4, gyro_std_radps: 0.1}
metric: {axis: x, step_m: 1.0, window_from_s: 5, window_to_s: 10}

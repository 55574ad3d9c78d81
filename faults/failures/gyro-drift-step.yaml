# Gyro drift during a step: a 1 m step in x at 2 s, the gyro's pitch-rate bias growing 0.01 rad/s
# per s from 2 s. Expected: as in hover, an offset growing with the bias.
name: gyro-drift-step
description: 1 m step in x at 2 s, gyro pitch-rate bias growing 0.01 rad/s^2 from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: gyro_bias, onset_s: 2, drift_B_radps2: [0, 0.01, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

# Gyro noise burst during a step: a 1 m step in x at 2 s, gyro noise 0.1 rad/s per axis 2-4 s.
# Expected: the step is flown through the jitter and done after it.
name: gyro-noise-step
description: 1 m step in x at 2 s, gyro noise 0.1 rad/s 2-4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: sensor_noise, onset_s: 2, end_s: 4, gyro_std_radps: 0.1}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

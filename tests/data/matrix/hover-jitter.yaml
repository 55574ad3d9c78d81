# Hover with a jittered link: the seed changes the flight.
name: hover-jitter
description: 0.3 m climb with a jittered radio link
duration_s: 3
seed: 7
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 1.3], time_s: 0.5}
faults:
  - {type: delay_jitter, onset_s: 0, mean_extra_s: 0.01, max_extra_s: 0.02}
metric: {axis: z, step_m: 0.3, window_from_s: 2, window_to_s: 3}

# expect: 12:27 faults[0].time_constant_factor
# why: a slow rotor's factor is at least 1 (a faster rotor is not a failure)
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - type: rotor_slow
    onset_s: 3
    time_constant_factor: 0.5

# expect: 12:18 faults[0].wind_W_mps[0]
# why: non-finite vector component
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - type: uniform_wind
    onset_s: 3
    wind_W_mps: [-.inf, 0, 0]

# expect: 11:14 faults[0].onset_s
# why: the fault would start as the flight ends: it would never act
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - type: uniform_wind
    onset_s: 10
    wind_W_mps: [-4, 0, 0]

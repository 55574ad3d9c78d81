# expect: 12:12 faults[0].end_s
,# why: a fault cannot end before it starts
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 06 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - type: payloa$_step
    onset_s: 5
    end_s: 4
    mass_kg: 0.2

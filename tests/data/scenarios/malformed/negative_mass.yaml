# expect: 12:14 faults[0].mass_kg
# why: a payload cannot have negative mass
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - type: payload_step
    onset_s: 3
    mass_kg: -0.2

# expect: 10:63 faults[0].end_s
# why: at physics_hz 1000 no step falls in [2.0001, 2.0009): the rotor never stops, yet its onset timed the recovery
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - {type: rotor_off, onset_s: 2.0001, rotor_index: 0, end_s: 2.0009}

# expect: 11:50 faults[0].end_s
# why: at mocap_hz 100 no motion-capture sample falls in [2.001, 2.009); the attitude steps that do (500 Hz) are not what a dropout acts on, and the flight was the fault-free one
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
rates: {mocap_hz: 100}
faults:
  - {type: mocap_dropout, onset_s: 2.001, end_s: 2.009}

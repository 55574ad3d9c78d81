# expect: 10:48 faults[0].end_s
# why: at position_hz 50 no packet is sent in [2.001, 2.019) (physics steps are): the link never fails, yet its onset timed the recovery
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - {type: link_outage, onset_s: 2.001, end_s: 2.019}

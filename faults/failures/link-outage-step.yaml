# Link outage: nothing gets through from t = 2 s to 2.3 s while a 1 m step in x starts at 2 s; the
# vehicle holds its last (hover) command, then gets the wound-up commands. The sweep lengthens it.
name: link-outage-step
description: 1 m step in x at 2 s, link down 2.0-2.3 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: link_outage, onset_s: 2, end_s: 2.3}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

# Link outage in hover: hover at 1 m, link down 2.0-2.3 s (sweep to 1 s). Expected: the vehicle
# keeps its last (hover) command, which is the right one: nothing to see.
name: link-outage-hover
description: hover at 1 m, link down 2.0-2.3 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: link_outage, onset_s: 2, end_s: 2.3}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

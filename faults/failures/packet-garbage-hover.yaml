# Corrupted packets (PX4 `garbage`): from t = 2 s to 4 s, 5 % of the command packets carry one field
# (roll, pitch, yaw or thrust) replaced by a value drawn over its whole range, while the vehicle
# hovers at 2 m. A wild roll or pitch held for 20 ms tips the vehicle hard.
name: packet-garbage-hover
description: hover at 2 m, 5 % of packets with a garbage field 2-4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 2], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 2]}
faults:
  - {type: packet_garbage, onset_s: 2, end_s: 4, probability: 0.05}
metric: {axis: z, step_m: 1.0, window_from_s: 7, window_to_s: 10}

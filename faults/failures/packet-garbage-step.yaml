# Garbage packets during a step: a 1 m step in x at 2 s, 5 % of packets 2-4 s with one field
# replaced by a uniform value over its range. Expected: as in hover, each wild 20 ms command tips
# the vehicle, which recovers; the step is done by the window [7, 10] s.
name: packet-garbage-step
description: 1 m step in x at 2 s, 5 % of packets with a garbage field 2-4 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: packet_garbage, onset_s: 2, end_s: 4, probability: 0.05}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

# expect: 10:34 faults[0].onset_s
# why: the flight ends at 4.01 s and its last packet is sent at 4.00 s (position_hz 50): a link outage from 4.005 s on, without an end, would never act
name: bad
duration_s: 4.01
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 2, window_to_s: 4}
faults:
  - {type: link_outage, onset_s: 4.005}

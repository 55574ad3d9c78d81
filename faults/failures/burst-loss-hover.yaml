# Burst loss in hover: hover at 1 m, 30 % of packets lost in bursts of 5 from 0.5 s (sweep 1-50).
# Expected: in hover consecutive commands hardly differ, so a held stale one costs little.
name: burst-loss-hover
description: hover at 1 m, 30 % packet loss in bursts of 5 from 0.5 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: burst_loss, onset_s: 0.5, loss_rate: 0.3, mean_burst_packets: 5}
metric: {axis: x, step_m: 1.0, window_from_s: 6, window_to_s: 10}

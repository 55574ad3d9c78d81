# expect: 13:25 faults[0].mean_burst_packets
# why: a loss rate of 0.9 needs bursts of at least 0.9 / 0.1 = 9 packets (p <= 1)
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
faults:
  - type: burst_loss
    onset_s: 3
    loss_rate: 0.9
    mean_burst_packets: 5

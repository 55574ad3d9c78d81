# Burst loss (Gilbert-Elliott): from t = 0.5 s, 30 % of the command packets are lost in bursts of 5
# packets (0.1 s at 50 Hz) on average; a 1 m step in x at t = 1 s. The sweep lengthens the bursts.
name: burst-loss-step
description: 30 % packet loss in bursts of 5 from 0.5 s, 1 m step in x at 1 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 1}
faults:
  - {type: burst_loss, onset_s: 0.5, loss_rate: 0.3, mean_burst_packets: 5}
metric: {axis: x, step_m: 1.0, window_from_s: 6, window_to_s: 10}

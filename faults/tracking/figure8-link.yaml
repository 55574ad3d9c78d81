# Tracking study 4 (issue 14): a figure-8 with a jittered (30 ms) and lossy (5 %) radio link.
# Choices: the figure-8 of figure8-payload (a = 1.5 m, 1 m/s at the crossing, from t = 1 s, 2 s
# ramp-in); from t = 5 s every command packet waits up to 30 ms more than the nominal 0.04 s (mean
# 15 ms extra) and 5 % of them are lost. 25 s. Tube 0.1 m, safety 1 m.
name: figure8-link
description: figure-8 at 1 m/s, link jitter up to 30 ms and 5 % loss from 5 s
duration_s: 25
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: figure8, centre_W_m: [0, 0, 1], amplitude_m: 1.5, peak_speed_mps: 1, start_s: 1, ramp_s: 2}
faults:
  - {type: delay_jitter, onset_s: 5, mean_extra_s: 0.015, max_extra_s: 0.03, loss_probability: 0.05}
tracking: {tube_radius_m: 0.1, safety_radius_m: 1.0}

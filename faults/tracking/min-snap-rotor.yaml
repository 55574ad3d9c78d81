# Tracking study 3 (issue 14): minimum snap through 6 waypoints; rotor 2 loses 20 % of its thrust,
# with imbalance vibration.
# Choices: waypoints at 1 m to 1.6 m height around a 2 m x 2 m square and back to the start, at an
# average speed of 0.8 m/s (7.31 m of chords: segment times 2.0, 2.0, 1.9, 1.8, 1.4 s), leaving at
# t = 1 s and arriving at t = 10.1 s, then holding; rotor 2 of eq 1 (rotor_index 1, at -Y) loses
# 20 % of thrust and torque at t = 5 s (at the third waypoint, (2, 2, 1.6) m) with a 0.3 N turning
# imbalance. 20 s. Tube 0.1 m, safety 1 m.
name: min-snap-rotor
description: minimum snap through 6 waypoints, rotor 2 at 80 % with imbalance from 5 s
duration_s: 20
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference:
  type: min_snap
  waypoints_W_m:
    - [0, 0, 1]
    - [1.5, 0.5, 1.3]
    - [2, 2, 1.6]
    - [0.5, 2, 1.3]
    - [-0.5, 1, 1]
    - [0, 0, 1]
  average_speed_mps: 0.8
  start_s: 1
faults:
  - {type: rotor_damage, onset_s: 5, rotor_index: 1, loss_fraction: 0.2, imbalance_N: 0.3}
tracking: {tube_radius_m: 0.1, safety_radius_m: 1.0}

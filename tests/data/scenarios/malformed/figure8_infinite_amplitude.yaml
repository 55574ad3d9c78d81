# expect: 10:16 reference.amplitude_m
# why: non-finite
name: bad
duration_s: 20
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference:
  type: figure8
  centre_W_m: [0, 0, 1]
  amplitude_m: .inf
  peak_speed_mps: 1
  start_s: 1
tracking: {tube_radius_m: 0.1}

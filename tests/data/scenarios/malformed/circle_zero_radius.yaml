# expect: 10:13 reference.radius_m
# why: a circle needs a radius > 0
name: bad
duration_s: 20
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference:
  type: circle
  centre_W_m: [0, 0, 1]
  radius_m: 0
  speed_mps: 1
  start_s: 1
tracking: {tube_radius_m: 0.1}

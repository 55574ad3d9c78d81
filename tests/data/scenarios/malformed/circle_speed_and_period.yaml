# expect: 11:14 reference.speed_mps
# why: give the speed or the period of a circle, not both
name: bad
duration_s: 20
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference:
  type: circle
  centre_W_m: [0, 0, 1]
  radius_m: 1
  speed_mps: 1
  period_s: 6
  start_s: 1
tracking: {tube_radius_m: 0.1}

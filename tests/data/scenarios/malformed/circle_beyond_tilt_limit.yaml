# expect: 11:14 reference.speed_mps
# why: 3 m/s on a 1 m circle needs 9 m/s^2 (0.75 rad of tilt), beyond the 0.5 rad tilt limit
name: bad
duration_s: 20
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference:
  type: circle
  centre_W_m: [0, 0, 1]
  radius_m: 1
  speed_mps: 3
  start_s: 1
tracking: {tube_radius_m: 0.1}

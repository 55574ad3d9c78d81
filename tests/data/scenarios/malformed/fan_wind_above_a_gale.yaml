# expect: 9:42 faults[0].c0_mps
# why: the eq 40 profile would blow 1e300 m/s; a wind fault blows at most 30 m/s (uniform_wind's cap)
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: fan_wind, onset_s: 1, c0_mps: 1.0e+300}
metric: {axis: x, step_m: 1.0, window_from_s: 5, window_to_s: 10}

# Tracking study 2 (issue 14): a 1 m circle at 2 m/s in a 4 m/s wind with Dryden turbulence.
# Choices: the circle in the horizontal plane at 1 m, centre (0, 0, 1) m, counter-clockwise from
# (1, 0, 1) m, rate ramped in over 3 s from t = 1 s (centripetal 4 m/s^2: 0.39 rad of tilt in still
# air, under the 0.5 rad limit); the wind blows along +X from t = 8 s, ramped over 1 s (so the
# relative air speed reaches 6 m/s on the upwind side), Dryden turbulence of 0.5 m/s intensity,
# 2.5 m length scale. 25 s. Tube 0.1 m, safety 1 m.
name: circle-wind
description: 1 m circle at 2 m/s, 4 m/s wind with turbulence from 8 s
duration_s: 25
seed: 1
initial: {position_W_m: [1, 0, 1], on_ground: false}
reference: {type: circle, centre_W_m: [0, 0, 1], radius_m: 1, speed_mps: 2, start_s: 1, ramp_s: 3}
faults:
  - type: uniform_wind
    onset_s: 8
    wind_W_mps: [4, 0, 0]
    ramp_s: 1
    turbulence: {intensity_mps: 0.5, length_scale_m: 2.5}
tracking: {tube_radius_m: 0.1, safety_radius_m: 1.0}

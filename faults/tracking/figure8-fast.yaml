# Tracking study 5 (issue 14): a fast figure-8, 3 m/s at the crossing, no fault.
# Choices: a = 2.5 m (a figure 5 m long): at 3 m/s the lemniscate asks for at most 9.55 / a =
# 3.8 m/s^2 horizontally (at theta = pi/4), 0.40 rad of tilt with drag, under the 0.5 rad limit (a =
# 1.5 m would need 6.4 m/s^2 and is rejected); from t = 1 s with a 3 s ramp-in. No fault: the
# study measures tracking at speed, and its paired (fault-free) flight is the same flight, so its
# fault-induced figures are 0 by construction. 20 s. Tube 0.2 m, safety 1.5 m.
name: figure8-fast
description: figure-8 at 3 m/s, no fault
duration_s: 20
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: figure8, centre_W_m: [0, 0, 1], amplitude_m: 2.5, peak_speed_mps: 3, start_s: 1, ramp_s: 3}
tracking: {tube_radius_m: 0.2, safety_radius_m: 1.5}

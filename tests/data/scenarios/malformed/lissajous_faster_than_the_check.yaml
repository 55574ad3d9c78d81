# expect: 7:113 reference.period_s
# why: x repeats every 5 ms (harmonic 200 of a 1 s period), 5 samples of the 1 ms feasibility check: at 1 kHz the phase can put every sample on a zero of its acceleration (1 mm, 3.9e4 m/s^2 was accepted)
name: bad
duration_s: 4
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: lissajous, centre_W_m: [0, 0, 1], amplitude_m: [1e-7, 0, 0], harmonic: [200, 0, 0], period_s: 1, start_s: 1, ramp_s: 0.5}
tracking: {tube_radius_m: 0.1, safety_radius_m: 1.0}

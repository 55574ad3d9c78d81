# Tracking study 1 (issue 14): a figure-8 at 1 m/s with a 200 g payload attached mid-flight.
# Choices: Gerono's lemniscate centred at (0, 0, 1) m with a = 1.5 m (3 m long, 1.5 m wide), 1 m/s at
# the crossing (theta' = 1 / (sqrt 2 * 1.5) = 0.471 rad/s, one figure every 13.3 s), leaving the
# centre at t = 1 s with a 2 s ramp-in; the payload (0.2 kg, as Fig 7a) attaches at t = 8 s, on its
# second pass, under the centre of mass. 25 s: almost two figures. Tube 0.1 m, safety 1 m; vibration
# over the whole flight.
name: figure8-payload
description: figure-8 at 1 m/s, 200 g payload at 8 s
duration_s: 25
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: figure8, centre_W_m: [0, 0, 1], amplitude_m: 1.5, peak_speed_mps: 1, start_s: 1, ramp_s: 2}
faults:
  - {type: payload_step, onset_s: 8, mass_kg: 0.2}
tracking: {tube_radius_m: 0.1, safety_radius_m: 1.0}

# All four rotors off at once (power loss) from a 3 m hover at t = 2 s: a free fall with drag from
# h = 2.95 m, impact at vt sqrt(1 - exp(-2 g h / vt^2)) = 7.27 m/s (vt = 17.8 m/s) 0.78 s later.
# Expected: every controller crashes with that impact speed (the controller has nothing to act on).
name: power-loss-hover
description: hover at 3 m, all rotors off at once at 2 s
duration_s: 4
seed: 1
initial: {position_W_m: [0, 0, 3], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 3]}
faults:
  - {type: rotor_off, onset_s: 2, at_once: true}
metric: {axis: z, step_m: 1.0, window_from_s: 3, window_to_s: 4}

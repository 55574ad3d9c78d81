# Rotor-telemetry dropout during a step: a 1 m step in x at 2 s, no ESC report 2.0-2.5 s (sweep to
# 2 s). Expected: the step moves the rotors away from the held speeds, so a law that reads the
# telemetry (indi) computes its increments from stale speeds; the others do not see it.
name: telemetry-dropout-step
description: 1 m step in x at 2 s, rotor telemetry stale 2.0-2.5 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 2}
faults:
  - {type: rotor_telemetry_dropout, onset_s: 2, end_s: 2.5}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

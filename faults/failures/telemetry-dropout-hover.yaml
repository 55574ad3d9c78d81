# Rotor-telemetry dropout in hover: hover at 1 m, no ESC report reaches the attitude controller
# 2.0-2.5 s (sweep to 2 s); it holds the last one (rotor_speed_age_s says stale). Expected: only a
# law that reads the telemetry sees it (indi: its increments, eq 8-11, start from the reported
# speeds); in hover at trim the held speeds are the true ones.
name: telemetry-dropout-hover
description: hover at 1 m, rotor telemetry stale 2.0-2.5 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: rotor_telemetry_dropout, onset_s: 2, end_s: 2.5}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

# Paper Fig 8 (simulation, section 5.2): speed control with 4 m/s wind along -X.
# Choices: hover at (0, 0, 1) m, then fly at 1 m/s along +X from t = 1 s; the wind steps on at
# t = 3 s. The paper: DOB at the desired speed "within 1 s", BS with an 8 % speed error, so the
# velocity is judged (step_mps: the 1 m/s commanded) over [5, 10] s.
name: fig8
description: 1 m/s along +X with 4 m/s wind along -X from 3 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: velocity, start_W_m: [0, 0, 1], velocity_W_mps: [1, 0, 0], start_s: 1}
faults:
  - type: uniform_wind
    onset_s: 3
    wind_W_mps: [-4, 0, 0]
metric: {axis: x, step_mps: 1.0, window_from_s: 5, window_to_s: 10, settle_from_s: 3}
paper:
  figure: Fig 8
  section: "5.2"
  results:
    dob: {text: "desired speed within 1 s", inside_band: true, within_s: 1}
    bs: {text: "SSE 8 %", sse_pct: 8, inside_band: false}

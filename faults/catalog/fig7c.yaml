# Paper Fig 7c (simulation, section 5.2): 4 m/s wind along -X from t = 3 s.
# Choices: hover at (0, 0, 1) m, a 1 m step along +X at t = 0.5 s, the wind as a step at t = 3 s.
# The paper: DOB back inside 2 % "within approximately 3 s", so steady state is judged over
# [7, 12] s (onset + 3 s + 1 s margin).
name: fig7c
description: 4 m/s wind along -X at 3 s after a 1 m step along X
duration_s: 12
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 0.5}
faults:
  - type: uniform_wind
    onset_s: 3
    wind_W_mps: [-4, 0, 0]
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 12, settle_from_s: 3}
paper:
  figure: Fig 7c
  section: "5.2"
  results:
    dob: {text: "SSE 2 % within approximately 3 s", sse_pct: 2, inside_band: true, within_s: 3}
    bs: {text: "cannot reach SSE 2 %", inside_band: false}

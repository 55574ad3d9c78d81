# A short climb with a payload step: small enough for unit tests of the matrix runner (about 4 s).
name: climb-payload
description: 0.5 m climb at 0.5 s, 100 g payload at 2 s
duration_s: 4
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 1.5], time_s: 0.5}
faults:
  - {type: payload_step, onset_s: 2, mass_kg: 0.1}
metric: {axis: z, step_m: 0.5, window_from_s: 3, window_to_s: 4}
paper:
  figure: "Test"
  results:
    dob: {text: "SSE 2 %", sse_pct: 2, inside_band: true}

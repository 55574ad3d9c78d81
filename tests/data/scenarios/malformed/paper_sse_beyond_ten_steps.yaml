# expect: 13:33 paper.results.dob.sse_pct
# why: no figure states a steady-state error of 1e308 % of the step; claims.csv printed its 309 digits
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
paper:
  figure: Fig 0
  section: "0"
  results:
    dob: {text: "SSE", sse_pct: 1e308, inside_band: false}

# expect: 13:72 paper.results.dob.within_s
# why: a time to the band after an event of a 10 s flight cannot be 1e308 s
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
    dob: {text: "SSE 2 % within 1e308 s", inside_band: true, within_s: 1e308}

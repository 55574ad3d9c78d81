# Paper Fig 7a (simulation, section 5.2): a 200 g payload attached during altitude hold.
# Choices (not printed in the paper): hover at 1 m, a 1 m altitude step at t = 0.5 s, the payload
# attached at t = 3 s (the paper's disturbance time) and removed at t = 14 s (the paper reports the
# overshoot of BS with c1i = 0.5 when it is removed). Steady state is judged over [8, 14] s, 5 s after
# the payload, with the payload still on.
name: fig7a
description: 200 g payload attached at 3 s (removed at 14 s) after a 1 m altitude step
duration_s: 20
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
faults:
  - type: payload_step
    onset_s: 3
    end_s: 14
    mass_kg: 0.2
metric: {axis: z, step_m: 1.0, window_from_s: 8, window_to_s: 14, settle_from_s: 3}
paper:
  figure: Fig 7a
  section: "5.2"
  results:
    dob: {text: "SSE 2 %", sse_pct: 2, inside_band: true}
    bs: {text: "SSE 10 %", sse_pct: 10, inside_band: false}
    bs-hi: {text: "well controlled with the payload; 15 % overshoot when it is removed", inside_band: true}

# Paper Fig 7b (simulation, section 5.2): 5 % of the collective thrust lost at t = 3 s.
# Choices: hover at 1 m, a 1 m altitude step at t = 0.5 s, all four rotors lose 5 % of thrust and
# torque from t = 3 s; steady state judged over [6, 12] s.
name: fig7b
description: 5 % collective thrust loss at 3 s after a 1 m altitude step
duration_s: 12
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
faults:
  - type: rotor_damage     # no rotor_index: collective
    onset_s: 3
    loss_fraction: 0.05
metric: {axis: z, step_m: 1.0, window_from_s: 6, window_to_s: 12, settle_from_s: 3}
paper:
  figure: Fig 7b
  section: "5.2"
  results:
    dob: {text: "SSE 2 % in the whole process", sse_pct: 2, inside_band: true}
    bs: {text: "quickly drops down, cannot be stabilized with SSE < 2 %", inside_band: false}

# Paper section 5.3.2, the additional experiment without payload: "SSE < 2 cm within 2 s".
# Choices: as fig10a-c without the payload: take-off from the ground, a 1 m altitude step at
# t = 1 s (so 2 cm is 2 % of the step), judged over [3, 12] s (step + 2 s), with the test bed's
# link jitter and motion-capture noise.
name: no-payload
description: altitude step from the ground, no payload
duration_s: 12
seed: 1
initial: {position_W_m: [0, 0, 0], on_ground: true}
reference: {type: step, start_W_m: [0, 0, 0.05], target_W_m: [0, 0, 1.05], time_s: 1}
faults:
  - type: delay_jitter
    onset_s: 0
    mean_extra_s: 0.01
    max_extra_s: 0.02
  - type: sensor_noise
    onset_s: 0
    position_std_m: 0.0003
    attitude_std_rad: 0.002
metric: {axis: z, step_m: 1.0, window_from_s: 3, window_to_s: 12, settle_from_s: 1}
paper:
  figure: section 5.3.2 (no payload)
  section: "5.3.2"
  results:
    dob: {text: "SSE < 2 cm within 2 s", sse_pct: 2, inside_band: true, within_s: 2}

# Paper Fig 12 (experiment, section 5.3.3): altitude control with one rotor cut by about 20 %.
# Reading: "about 20 % of a rotor is cut off" is taken as 20 % of that rotor's thrust and drag
# torque (cutting 20 % of the blade length would remove more, roughly 1 - 0.8^3 ~ 50 % at a fixed
# speed; the paper does not say which). No imbalance force: the paper reports none for this flight.
# Choices: rotor 0 damaged from t = 0, take-off from the ground, a 1 m altitude step at t = 1 s;
# DOB "SSE 2 % within 2.5 s", so steady state is judged over [4.5, 12] s (step + 2.5 s + 1 s).
name: fig12
description: altitude step from the ground with rotor 0 losing 20 % of its thrust and torque
duration_s: 12
seed: 1
initial: {position_W_m: [0, 0, 0], on_ground: true}
reference: {type: step, start_W_m: [0, 0, 0.05], target_W_m: [0, 0, 1.05], time_s: 1}
faults:
  - type: rotor_damage
    onset_s: 0
    rotor_index: 0
    loss_fraction: 0.2
  - type: delay_jitter
    onset_s: 0
    mean_extra_s: 0.01
    max_extra_s: 0.02
  - type: sensor_noise
    onset_s: 0
    position_std_m: 0.0003
    attitude_std_rad: 0.002
metric: {axis: z, step_m: 1.0, window_from_s: 4.5, window_to_s: 12, settle_from_s: 1}
paper:
  figure: Fig 12
  section: "5.3.3"
  results:
    dob: {text: "SSE 2 % within 2.5 s", sse_pct: 2, inside_band: true, within_s: 2.5}
    bs: {text: "unlikely to reach the desired altitude", inside_band: false}

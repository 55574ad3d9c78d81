# Paper Fig 10a (experiment, section 5.3.2): altitude control carrying a 50 g payload.
# Choices: the vehicle takes off from the ground carrying the payload from t = 0 (the plant rests it
# on the ground with its centre of mass at z = 0.05 m, so initial.position_W_m's z is not used), a
# 1 m altitude step from 0.05 m to 1.05 m at t = 1 s, steady state judged over [6, 12] s. The test
# bed's radio link and motion capture are modelled: 0.04 s nominal delay plus a jitter of mean
# 0.01 s bounded by 0.02 s (Fig 6b: about 0.06 s command-to-response with the 0.017 s rotor lag,
# "not fixed"), and Vicon noise of 0.3 mm and 0.002 rad.
name: fig10a
description: altitude step from the ground carrying a 50 g payload
duration_s: 12
seed: 1
initial: {position_W_m: [0, 0, 0], on_ground: true}
reference: {type: step, start_W_m: [0, 0, 0.05], target_W_m: [0, 0, 1.05], time_s: 1}
faults:
  - type: payload_step
    onset_s: 0
    mass_kg: 0.05
  - type: delay_jitter
    onset_s: 0
    mean_extra_s: 0.01
    max_extra_s: 0.02
  - type: sensor_noise
    onset_s: 0
    position_std_m: 0.0003
    attitude_std_rad: 0.002
metric: {axis: z, step_m: 1.0, window_from_s: 6, window_to_s: 12, settle_from_s: 1}
paper:
  figure: Fig 10a
  section: "5.3.2"
  results:
    dob: {text: "SSE 2 %", sse_pct: 2, inside_band: true}
    bs: {text: "only a slight difference from DOB"}

# Paper Fig 14 (experiment, section 5.3.4): translation along X into the wind of an electric fan at
# (-0.6, 0, 0.85) m blowing along +X (eq 40), with the 12.5 x 12.5 cm board that about doubles drag.
# Choices: hover at (0.6, 0, 0.85) m (on the jet axis, eq 40 gives 1.70 m/s there), the fan on from
# t = 0 with a 1 s ramp-up, a ramp reference towards the fan to x = -0.25 m (2.99 m/s there by eq
# 40; the paper quotes 2.8) at 0.25 m/s from t = 1 s, arriving at t = 4.4 s; the step judged is the
# 0.85 m travel. DOB "SSE 2 % within about 2 s", so steady state is judged over [7, 14] s.
name: fig14
description: ramp along -X into the fan's jet, with the drag board
duration_s: 14
seed: 1
initial: {position_W_m: [0.6, 0, 0.85], on_ground: false}
reference: {type: ramp, start_W_m: [0.6, 0, 0.85], target_W_m: [-0.25, 0, 0.85], start_s: 1, speed_mps: 0.25}
faults:
  - type: fan_wind
    onset_s: 0
    ramp_up_s: 1
    position_W_m: [-0.6, 0, 0.85]
    direction_W: [1, 0, 0]
  - type: drag_board
    onset_s: 0
    multiplier: 2.0
  - type: delay_jitter
    onset_s: 0
    mean_extra_s: 0.01
    max_extra_s: 0.02
  - type: sensor_noise
    onset_s: 0
    position_std_m: 0.0003
    attitude_std_rad: 0.002
metric: {axis: x, step_m: 0.85, window_from_s: 7, window_to_s: 14, settle_from_s: 4.4}
paper:
  figure: Fig 14
  section: "5.3.4"
  results:
    dob: {text: "SSE 2 % within about 2 s, less vibration", sse_pct: 2, inside_band: true, within_s: 2,
          less_vibration_than: bs}
    bs: {text: "SSE about 5 %", sse_pct: 5, inside_band: false}

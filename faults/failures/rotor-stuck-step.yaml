# Rotor stuck (PX4 `failure motor stuck`): hovering at 1 m, rotor 2 (index 1) holds its hover speed
# from t = 2 s while a 1 m altitude step follows at t = 3 s. The other three must carry the climb
# and the stuck rotor's yaw torque stays at hover. Judged on z over [7, 10] s.
name: rotor-stuck-step
description: rotor 1 stuck at its hover speed from 2 s, 1 m climb at 3 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 3}
faults:
  - {type: rotor_stuck, onset_s: 2, rotor_index: 1}
metric: {axis: z, step_m: 1.0, window_from_s: 7, window_to_s: 10}

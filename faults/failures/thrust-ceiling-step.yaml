# Thrust ceiling: from t = 0.5 s every rotor tops out at 4000 RPM (4 x 2.56e-5 x 4000^1.37 = 8.9 N
# of the 5.37 N weight, 1.65 g) before a 1 m climb at t = 1 s. The sweep lowers the ceiling towards
# the hover speed (2781 RPM), where the vehicle can no longer climb, then no longer hover.
name: thrust-ceiling-step
description: rotor top speed 4000 RPM from 0.5 s, 1 m climb at 1 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 1}
faults:
  - {type: thrust_ceiling, onset_s: 0.5, max_speed_rpm: 4000}
metric: {axis: z, step_m: 1.0, window_from_s: 6, window_to_s: 10}

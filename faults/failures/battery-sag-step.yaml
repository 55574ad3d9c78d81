# Battery sag through a climb: a 1 m climb from 1 m at t = 2 s, the top speed falling from 8000
# RPM at 1000 RPM/s from 1 s. Expected: as in the hover study, the ceiling passes the hover speed
# (2781 RPM) at 6.2 s and every controller sinks to a hard landing, from 2 m.
name: battery-sag-step
description: 1 m climb at 2 s, top speed 8000 RPM falling 1000 RPM/s from 1 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 2}
faults:
  - {type: thrust_ceiling, onset_s: 1, max_speed_rpm: 8000, decline_rpm_per_s: 1000}
metric: {axis: z, step_m: 1.0, window_from_s: 8, window_to_s: 10}

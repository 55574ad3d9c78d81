# Battery sag: hovering at 2 m, the top speed falls from 8000 RPM by 1000 RPM/s from t = 1 s, so it
# passes the hover speed (2781 RPM) at about t = 6.2 s and the vehicle sinks to the ground. Expected:
# every controller descends; how hard it lands is the impact speed (crashed above 1 m/s).
name: battery-sag-hover
description: top speed 8000 RPM falling 1000 RPM/s from 1 s, hover at 2 m
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 2], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 2]}
faults:
  - {type: thrust_ceiling, onset_s: 1, max_speed_rpm: 8000, decline_rpm_per_s: 1000}
metric: {axis: z, step_m: 1.0, window_from_s: 8, window_to_s: 10}

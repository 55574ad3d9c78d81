# Thrust ceiling in hover: hover at 1 m, every rotor's top speed 4000 RPM from 0.5 s (sweep
# 8000-2800). Expected: nothing while the ceiling is above the hover speed 2781 RPM plus the
# attitude loop's margin; near it the attitude loop saturates. The test bed's motion-capture noise
# (fig10's 0.3 mm, 2 mrad per sample) keeps the loops working. Judged on z over [6, 10] s.
name: thrust-ceiling-hover
description: hover at 1 m with motion-capture noise, rotor top speed 4000 RPM from 0.5 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: thrust_ceiling, onset_s: 0.5, max_speed_rpm: 4000}
  - {type: sensor_noise, onset_s: 0, position_std_m: 0.0003, attitude_std_rad: 0.002}
metric: {axis: z, step_m: 1.0, window_from_s: 6, window_to_s: 10}

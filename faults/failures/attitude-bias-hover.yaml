# Motion-capture attitude bias in hover: hover at 1 m, the heading reads +0.1 rad from 0.5 s.
# Expected: the position loop's tilt goes out through a heading 0.1 rad off, which matters only
# when it has to push: in hover almost nothing (the yaw loop turns the vehicle by -0.1 rad,
# which a hover does not mind). Judged on x over [6, 10] s.
name: attitude-bias-hover
description: hover at 1 m, yaw reads +0.1 rad from 0.5 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: attitude_bias, onset_s: 0.5, bias_rad: [0, 0, 0.1]}
metric: {axis: x, step_m: 1.0, window_from_s: 6, window_to_s: 10}

# Motion-capture attitude bias: the heading reads 0.1 rad off from t = 0.5 s, then a 1 m step in x
# at t = 1 s. The position loop turns its tilt command through the wrong heading, so the step is
# flown at 0.1 rad to the side before the loop corrects it. The sweep grows the bias.
name: attitude-bias-step
description: yaw reads +0.1 rad from 0.5 s, 1 m step in x at 1 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [1, 0, 1], time_s: 1}
faults:
  - {type: attitude_bias, onset_s: 0.5, bias_rad: [0, 0, 0.1]}
metric: {axis: x, step_m: 1.0, window_from_s: 6, window_to_s: 10}

# On-board attitude-estimate bias in hover (an AHRS converged to a wrong vertical): hover at 1 m,
# from 2 s the attitude the on-board loop reads is the true one turned 0.02 rad about world Y
# (sweep 0-0.2 rad). Every attitude loop holds the estimate at its command, so the true vehicle
# pitches -0.02 rad and pushes along -x with g sin(0.02) = 0.196 m/s^2, until the position loop
# commands +0.02 rad: a PD loop (se3, indi) holds x = -0.196 / 6.5 = -30 mm (3 %), an integral or
# observer returns it. Judged on x.
name: attitude-estimate-bias-hover
description: hover at 1 m, on-board attitude estimate 0.02 rad off about world Y from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: attitude_estimate_bias, onset_s: 2, error_W_rad: [0, 0.02, 0]}
metric: {axis: x, step_m: 1.0, window_from_s: 7, window_to_s: 10}

# Rotor stuck in hover: hover at 1 m, rotor 2 (index 1, at -Y) stuck at 3100 RPM from 2 s (11 %
# above its hover speed of 2781 RPM). Expected: no hover holds the heading (roll balance needs
# F4 = F2, pitch F1 = F3, the yaw balance of eq 35 then all four at 3100 RPM, (3100 / 2781)^1.37
# = 16 % more thrust than the weight), so a law that holds yaw either climbs away or gives up
# roll and flips: no registered law trades the heading for altitude (a spinning hover, Mueller
# and D'Andrea 2014). Stuck at its hover speed instead, the rotor changes nothing in hover (the
# climb of the step study is what needs more of it). Judged on z over [7, 10] s.
name: rotor-stuck-hover
description: hover at 1 m, rotor 1 stuck at 3100 RPM from 2 s
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: hold, position_W_m: [0, 0, 1]}
faults:
  - {type: rotor_stuck, onset_s: 2, rotor_index: 1, speed_rpm: 3100}
metric: {axis: z, step_m: 1.0, window_from_s: 7, window_to_s: 10}

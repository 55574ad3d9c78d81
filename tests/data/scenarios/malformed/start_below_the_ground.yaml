# expect: 6:25 initial.position_W_m
# why: z = 0.04 m is below the body's 0.05 m half height: the box would start inside the ground
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 0.04], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}

# expect: 7:59 reference.target_W_m
# why: a reference beyond 1000 m of the origin cannot be followed: a flight there counts as diverged
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 1.0e+300], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}

# expect: 4:13 duration_s
# why: 600 s at physics_hz 1e5 is 6e7 physics steps, above the 2e7 a flight may take (its trace held 3 GB)
name: bad
duration_s: 600
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
rates: {physics_hz: 100000}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}

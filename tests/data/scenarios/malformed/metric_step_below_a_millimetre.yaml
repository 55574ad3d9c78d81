# expect: 8:27 metric.step_m
# why: a step below 1 mm is below what motion capture resolves; its errors in % of the step overflow (SSE inf)
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: x, step_m: 5.0e-324, window_from_s: 5, window_to_s: 10}

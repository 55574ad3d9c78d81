# expect: 7:9 metric
# why: a trajectory has no step: it is judged by tracking:, not metric:
name: bad
duration_s: 20
seed: 1
reference: {type: circle, centre_W_m: [0, 0, 1], radius_m: 1, speed_mps: 1, start_s: 1}
metric: {axis: x, step_m: 1.0, window_from_s: 5, window_to_s: 20}
initial: {position_W_m: [1, 0, 1], on_ground: false}

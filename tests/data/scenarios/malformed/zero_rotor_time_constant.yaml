# expect: 9:32 rates.rotor_time_constant_s
# why: eq 2 divides by the rotor time constant (issue 11: the reader allowed 0)
name: bad
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}
rates: {rotor_time_constant_s: 0}

# expect: 4:14 description
# why: a newline in a title ended the gnuplot string and ran the next line as a command (system() runs a shell)
name: bad
description: "x\nsystem(\"id\")"
duration_s: 10
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: step, start_W_m: [0, 0, 1], target_W_m: [0, 0, 2], time_s: 0.5}
metric: {axis: z, step_m: 1.0, window_from_s: 5, window_to_s: 10}

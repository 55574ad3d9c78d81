# expect: 7:67 reference.velocity_W_mps
# why: 20 m/s for 99 s leads 1980 m from the origin, beyond the 1000 m where a flight counts as diverged
name: bad
duration_s: 100
seed: 1
initial: {position_W_m: [0, 0, 1], on_ground: false}
reference: {type: velocity, start_W_m: [0, 0, 1], velocity_W_mps: [20, 0, 0], start_s: 1}
metric: {axis: x, step_mps: 20, window_from_s: 5, window_to_s: 100}

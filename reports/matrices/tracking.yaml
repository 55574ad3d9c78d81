# The tracking matrix (issue 14): the five trajectory studies of faults/tracking, every registered
# controller, three seeds, each cell flown twice (paired: the same scenario and seed without its
# faults), so that the fault's own effect on the tracking error is measured apart from each
# controller's nominal tracking. CI (.ci/run) runs it.
name: tracking
description: faults/tracking x {dob, bs, bs-hi, pid, se3, indi} x seeds 1-3, paired with fault-free flights
catalog: ../../faults/tracking
scenarios: all
controllers: [dob, bs, bs-hi, pid, se3, indi]
seeds: [1, 2, 3]
paired: true
store_traces: true
gates:
  # Every trajectory is flown to its end by every controller.
  - {name: no-divergence, kind: no_divergence}
  # The observer's promise on trajectories: the fault moves DOB off its own fault-free path less
  # than it moves plain backstepping, on each study and seed.
  - {name: dob-fault-rmse-below-bs, kind: compare, metric: tracking.fault_delta_rmse_3d_m, better: dob, worse: bs}

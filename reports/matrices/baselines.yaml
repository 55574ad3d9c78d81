# The baselines matrix (issue 13): the paper's controllers (dob, bs, bs-hi) beside the three
# standard baselines (pid: PX4 v1.14 cascade, se3: Lee et al. 2010, indi: Smeur et al. 2016) on
# every study of the catalog, three seeds each (the experiment studies draw link jitter and sensor
# noise from the seed). The ranking per metric and fault family is OUT/ranking.md; CI (.ci/run)
# holds it to no divergence.
name: baselines
description: catalog x {dob, bs, bs-hi, pid, se3, indi} x 3 seeds, ranked per metric and fault family
catalog: ../../faults/catalog
scenarios: all
controllers: [dob, bs, bs-hi, pid, se3, indi]
seeds: [1, 2, 3]
store_traces: false
gates:
  - {name: no-divergence, kind: no_divergence}

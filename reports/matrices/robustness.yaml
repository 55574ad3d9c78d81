# Robustness sweeps: each controller's steady-state error against fault severity, and the breaking
# point (first severity outside the 2 % band): payload 10-300 g (Fig 7a's scenario), collective
# thrust loss 0-40 % (Fig 7b's), head wind 0-8 m/s (Fig 7c's), link jitter bound 15-60 ms with a 10 ms mean (Fig 10a's).
name: robustness
description: fault severity sweeps on the paper's scenarios x {dob, bs, bs-hi, pid, se3, indi}
catalog: ../../faults/catalog
scenarios: [fig7a, fig7b, fig7c, fig10a]
controllers: [dob, bs, bs-hi, pid, se3, indi]
store_traces: false
sweeps:
  - {parameter: "faults[0].mass_kg", values: [0.01, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3], scenarios: [fig7a]}
  - {parameter: "faults[0].loss_fraction", range: {from: 0, to: 0.4, step: 0.05}, scenarios: [fig7b]}
  - {parameter: "faults[0].wind_W_mps[0]", values: [0, -1, -2, -3, -4, -5, -6, -7, -8], scenarios: [fig7c]}
  - {parameter: "faults[1].max_extra_s", values: [0.015, 0.02, 0.03, 0.04, 0.05, 0.06], scenarios: [fig10a]}
gates:
  - {name: no-divergence, kind: no_divergence}

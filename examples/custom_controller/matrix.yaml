# The example's matrix: pd beside the paper's controllers on a payload step (Fig 7a's scenario), a
# collective thrust loss (Fig 7b's) and a head wind (Fig 7c's), with a payload sweep. Scenario names
# resolve in the installed catalog.
name: pd-example
description: pd (examples/custom_controller) beside dob and bs
scenarios: [fig7a, fig7b, fig7c]
controllers: [pd, dob, bs]
store_traces: true
sweeps:
  - {parameter: "faults[0].mass_kg", values: [0.05, 0.1, 0.2, 0.3], scenarios: [fig7a]}
gates:
  - {name: no-divergence, kind: no_divergence}
  - {name: dob-beats-pd-sse, kind: compare, metric: sse_abs_pct, better: dob, worse: pd}

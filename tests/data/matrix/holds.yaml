# The small matrix's scenarios with gates that hold (the CLI's exit-0 test).
name: holds
catalog: .
scenarios: [climb-payload]
controllers: [dob, bs]
gates:
  - {name: dob-sse, kind: threshold, metric: sse_abs_pct, max: 50, controllers: [dob]}
  - {name: no-divergence, kind: no_divergence}

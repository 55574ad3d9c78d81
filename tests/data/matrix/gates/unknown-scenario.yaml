# A gate scoped to a scenario the matrix does not have (a typo): exit 2, not a gate that fails.
name: unknown-scenario
catalog: ..
scenarios: [climb-payload]
controllers: [dob, bs]
gates:
  - {name: g, kind: threshold, metric: sse_abs_pct, max: 1000, scenarios: [climb-paylod]}

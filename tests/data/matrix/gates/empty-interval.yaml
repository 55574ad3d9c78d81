# A threshold gate with min > max: no value could hold it.
name: empty-interval
catalog: ..
scenarios: [climb-payload]
controllers: [dob, bs]
gates:
  - {name: g, kind: threshold, metric: sse_abs_pct, min: 5, max: 1}

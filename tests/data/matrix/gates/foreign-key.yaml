# A no_divergence gate with a threshold's keys, which it would ignore.
name: foreign-key
catalog: ..
scenarios: [climb-payload]
controllers: [dob, bs]
gates:
  - {name: g, kind: no_divergence, metric: sse_abs_pct, max: 1}

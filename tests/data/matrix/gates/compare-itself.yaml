# A compare gate of a controller with itself: it would prove nothing.
name: compare-itself
catalog: ..
scenarios: [climb-payload]
controllers: [dob, bs]
gates:
  - {name: g, kind: compare, metric: sse_abs_pct, better: dob, worse: dob}

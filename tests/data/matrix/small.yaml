# The matrix of the runner's tests: 2 scenarios, 2 controllers, a payload sweep, 2 seeds.
name: small
catalog: .
scenarios: [climb-payload, hover-jitter]
controllers:
  - dob
  - {name: bs-soft, base: bs, gains: {c2_per_s: 4}}
sweeps:
  - {parameter: "faults[0].mass_kg", values: [0.05, 0.2], scenarios: [climb-payload]}
seeds: [1, 2]
gates:
  - {name: dob-sse, kind: threshold, metric: sse_abs_pct, max: 50, controllers: [dob]}
  - {name: dob-beats-bs, kind: compare, metric: sse_abs_pct, better: dob, worse: bs-soft, paper_only: true}
  - {name: no-divergence, kind: no_divergence}
  - {name: impossible, kind: threshold, metric: sse_abs_pct, max: 0.0001, controllers: [bs-soft]}

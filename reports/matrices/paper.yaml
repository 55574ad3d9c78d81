# The paper matrix: every study of Dong et al. (2014) in faults/catalog, flown by the paper's
# DOB-backstepping controller, plain backstepping (c1i = 0.05) and the high-integral variant
# (c1i = 0.5). `quadfault paper` and CI (.ci/run) run it; its gates are the paper's main claims.
name: paper
description: Dong, Gu, Zhu, Ding (2014) catalog x {dob, bs, bs-hi}
catalog: ../../faults/catalog
scenarios: all
controllers: [dob, bs, bs-hi]
store_traces: true
gates:
  # The paper's main claim: the DOB controller holds the 2 % band in every study.
  - {name: dob-inside-band, kind: threshold, metric: sse_abs_pct, max: 2.0, controllers: [dob], paper_only: true}
  # And does better than the plain backstepping baseline on steady-state error.
  - {name: dob-beats-bs-sse, kind: compare, metric: sse_abs_pct, better: dob, worse: bs, paper_only: true}
  # No controller may diverge in any study.
  - {name: no-divergence, kind: no_divergence}

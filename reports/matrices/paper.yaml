# The paper matrix: every study of Dong et al. (2014) in faults/catalog, flown by the paper's
# DOB-backstepping controller, plain backstepping (c1i = 0.05) and the high-integral variant
# (c1i = 0.5), with the three standard baselines as extra rows (pid, se3, indi: recorded and in the
# report; the paper's claims stay gated on dob and bs only). `quadfault paper` and CI (.ci/run) run
# it; its gates are the paper's main claims.
name: paper
description: Dong, Gu, Zhu, Ding (2014) catalog x {dob, bs, bs-hi}
catalog: ../../faults/catalog
scenarios: all
controllers: [dob, bs, bs-hi, pid, se3, indi]
store_traces: true
gates:
  # The paper's main claim, where our plant reproduces it: the DOB controller holds the 2 % band.
  - {name: dob-inside-band, kind: threshold, metric: sse_abs_pct, max: 2.0, controllers: [dob],
     scenarios: [fig7b, fig7c, fig8, fig10a, fig12, fig14, no-payload]}
  # Under a payload our DOB sits 0.1-0.4 points outside the band: the slow root of eq 15 with the
  # paper's gains (c1p = 2, c1i = 0.05: s = -0.025/s, tau 40 s) leaves a ~1.3 % tail after the step
  # for every controller, and the payload's transient adds to it (README, "Reproducing the paper").
  # This gate holds it there, so a regression cannot hide behind the unreproduced claim.
  - {name: dob-payload-near-band, kind: threshold, metric: sse_abs_pct, max: 2.5, controllers: [dob],
     scenarios: [fig7a, fig10b, fig10c]}
  # The paper's other half: plain backstepping does not reach the band under these faults (it also
  # proves the faults still act on the plant).
  - {name: bs-outside-band, kind: threshold, metric: sse_abs_pct, min: 2.0, controllers: [bs],
     scenarios: [fig7a, fig7b, fig7c, fig8, fig10b, fig10c, fig12, fig14]}
  # DOB does better than the plain backstepping baseline on steady-state error in every study.
  - {name: dob-beats-bs-sse, kind: compare, metric: sse_abs_pct, better: dob, worse: bs, paper_only: true}
  # No controller (the baselines included) may diverge in any study.
  - {name: no-divergence, kind: no_divergence}

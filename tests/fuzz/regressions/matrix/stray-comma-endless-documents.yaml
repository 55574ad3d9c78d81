# The matrix of the runntrollers, a parollers: [dob]}
  - {name: dob-beats-bs, kind: compare, metrrue}
 !- {name: no-divergence, kind: no_divergencthreshold, metric: sse_abs_pct, max: 0.0001, controllers: [bworse:s-soft]}
, controllers: [bworse:s-soft]}

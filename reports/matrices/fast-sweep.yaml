# A fast sweep on the reference plant (RK4, exact rotor lag; about a quarter of Bullet's cost per
# flight and within 1 mm of it over every catalog flight, tests/faults/plant_agreement_test.cpp):
# the robustness sweeps at finer steps and over 4 seeds of the link jitter and sensor noise, 300+
# cells in seconds. Fly it with `quadfault matrix run reports/matrices/fast-sweep.yaml --out out/fast`;
# `--plant bullet` flies the same cells in the Bullet plant (other ids and digest, so other files).
name: fast-sweep
description: finer fault severity sweeps and seeds on the reference plant x {dob, bs}
catalog: ../../faults/catalog
scenarios: [fig7a, fig7b, fig10a]
controllers: [dob, bs]
plant: reference
store_traces: false
seeds: [1, 2, 3, 4]
sweeps:
  - {parameter: "faults[0].mass_kg", range: {from: 0.02, to: 0.4, step: 0.02}, scenarios: [fig7a]}
  - {parameter: "faults[0].loss_fraction", range: {from: 0, to: 0.45, step: 0.025}, scenarios: [fig7b]}
  - {parameter: "faults[1].max_extra_s", values: [0.015, 0.02, 0.03, 0.04, 0.05, 0.06, 0.08, 0.1], scenarios: [fig10a]}
gates:
  - {name: no-divergence, kind: no_divergence}

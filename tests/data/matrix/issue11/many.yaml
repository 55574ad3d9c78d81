# 118 short cells (a payload sweep, two controllers): a cell phase long enough to kill a run in it,
# and plots enough for an output phase to kill it in (tests/cli/kill_resume.sh).
name: many
catalog: ..
scenarios: [climb-payload]
controllers: [dob, bs]
sweeps:
  - {parameter: "faults[0].mass_kg", range: {from: 0.01, to: 0.3, step: 0.005}}
gates:
  - {name: no-divergence, kind: no_divergence}

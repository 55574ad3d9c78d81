# A matrix whose gate names an unknown metric (the CLI's exit-2 test).
name: bad
catalog: .
gates: [{name: g, kind: threshold, metric: nope, max: 1}]
scenarios: [climb-payload]
controllers: [dob]

name: t
scenarios: [fig7a]
controllers: [dob]
sweeps: [{parameter: "faults[0].mass_kg", range: {from: 0.01, to: 1e300, step: 1e-300}}]

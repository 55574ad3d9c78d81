name: t
scenarios: [fig7a]
controllers: [dob]
sweeps: [{parameter: "faults[0].mass_kg", range: {from: 5e-321, to: 1e-320, step: 5e-321}}]

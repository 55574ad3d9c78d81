# 10000 sweep values x 6 seeds x 2 controllers = 120000 cells, over matrix::kMaxCells: refused before
# any cell is made (a matrix 50 times this size once ran out of memory, exit 3).
name: too-many-cells
catalog: .
scenarios: [climb-payload]
controllers: [dob, bs]
seeds: [1, 2, 3, 4, 5, 6]
sweeps: [{parameter: "faults[0].mass_kg", range: {from: 0.0005, to: 5, step: 0.0005}}]

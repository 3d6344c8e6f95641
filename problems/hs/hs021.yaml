name: hs021
description: >
  Hock–Schittkowski problem 21: a separable quadratic with one linear inequality and bounds (the
  solution is a bound vertex). n = 2; 1 inequality, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 0.01*x[0]^2 + x[1]^2 - 100"
        - "g1 = 10*x[0] - x[1] - 10"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [-1.0, -1.0]
design_variables:
  x: { lower: [2.0, -50.0], upper: 50.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -99.96
  known_solution: { x: [2.0, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 21"

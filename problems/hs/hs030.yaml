name: hs030
description: >
  Hock–Schittkowski problem 30: the squared norm outside a cylinder, with bounds. n = 3; 1
  inequality, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]^2 + x[1]^2 + x[2]^2"
        - "g1 = x[0]^2 + x[1]^2 - 1"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [1.0, 1.0, 1.0]
design_variables:
  x: { lower: [1.0, -10.0, -10.0], upper: 10.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 1.0
  known_solution: { x: [1.0, 0.0, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 30"

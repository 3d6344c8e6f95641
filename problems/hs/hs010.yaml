name: hs010
description: >
  Hock–Schittkowski problem 10: a linear objective over the inside of an ellipse (one nonlinear
  inequality). n = 2; 1 inequality, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0] - x[1]"
        - "g1 = -3*x[0]^2 + 2*x[0]*x[1] - x[1]^2 + 1"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [-10.0, 10.0]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -1.0
  known_solution: { x: [0.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 10"

name: hs012
description: >
  Hock–Schittkowski problem 12: a convex quadratic minimized inside an ellipse (one nonlinear
  inequality). n = 2; 1 inequality, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 0.5*x[0]^2 + x[1]^2 - x[0]*x[1] - 7*x[0] - 7*x[1]"
        - "g1 = 25 - 4*x[0]^2 - x[1]^2"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [0.0, 0.0]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -30.0
  known_solution: { x: [2.0, 3.0] }
  reference: "Hock & Schittkowski (1981), problem 12"

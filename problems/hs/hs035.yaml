name: hs035
description: >
  Hock–Schittkowski problem 35: a convex quadratic with one linear inequality and nonnegativity .
  n = 3; 1 inequality, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 9 - 8*x[0] - 6*x[1] - 4*x[2] + 2*x[0]^2 + 2*x[1]^2 + x[2]^2 + 2*x[0]*x[1] + 2*x[0]*x[2]"
        - "g1 = 3 - x[0] - x[1] - 2*x[2]"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [0.5, 0.5, 0.5]
design_variables:
  x: { lower: 0.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.1111111111111111
  known_solution: { x: [1.3333333333333333, 0.7777777777777778, 0.4444444444444444] }
  reference: "Hock & Schittkowski (1981), problem 35"

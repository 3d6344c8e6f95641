name: hs065
description: >
  Hock–Schittkowski problem 65: a convex quadratic inside a sphere, with bounds (Murtagh and
  Sargent). n = 3; 1 inequality, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[0] + x[1] - 10)^2/9 + (x[2] - 5)^2"
        - "g1 = 48 - x[0]^2 - x[1]^2 - x[2]^2"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [-5.0, 5.0, 0.0]
design_variables:
  x: { lower: [-4.5, -4.5, -5.0], upper: [4.5, 4.5, 5.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.9535288567
  known_solution: { x: [3.650461821, 3.650461821, 4.6204170507] }
  reference: "Hock & Schittkowski (1981), problem 65"

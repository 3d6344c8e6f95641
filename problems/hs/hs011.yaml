name: hs011
description: >
  Hock–Schittkowski problem 11: a convex quadratic minimized above a parabola (one nonlinear
  inequality, active at the solution). n = 2; 1 inequality, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 5)^2 + x[1]^2 - 25"
        - "g1 = -x[0]^2 + x[1]"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [4.9, 0.1]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -8.498464223
  known_solution: { x: [1.234772825, 1.524663929] }
  reference: "Hock & Schittkowski (1981), problem 11"

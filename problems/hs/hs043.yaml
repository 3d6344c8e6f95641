name: hs043
description: >
  Hock–Schittkowski problem 43: the Rosen–Suzuki problem: a convex quadratic with three convex
  quadratic inequalities. n = 4; 3 inequalities, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]^2 + x[1]^2 + 2*x[2]^2 + x[3]^2 - 5*x[0] - 5*x[1] - 21*x[2] + 7*x[3]"
        - "g1 = 8 - x[0]^2 - x[1]^2 - x[2]^2 - x[3]^2 - x[0] + x[1] - x[2] + x[3]"
        - "g2 = 10 - x[0]^2 - 2*x[1]^2 - x[2]^2 - 2*x[3]^2 + x[0] + x[3]"
        - "g3 = 5 - 2*x[0]^2 - x[1]^2 - x[2]^2 - 2*x[0] + x[1] + x[3]"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [0.0, 0.0, 0.0, 0.0]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
  g3: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -44.0
  known_solution: { x: [0.0, 1.0, 2.0, -1.0] }
  reference: "Hock & Schittkowski (1981), problem 43"

name: hs023
description: >
  Hock–Schittkowski problem 23: the squared norm with five inequalities (one linear, four
  quadratic) and bounds. n = 2; 5 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]^2 + x[1]^2"
        - "g1 = x[0] + x[1] - 1"
        - "g2 = x[0]^2 + x[1]^2 - 1"
        - "g3 = 9*x[0]^2 + x[1]^2 - 9"
        - "g4 = x[0]^2 - x[1]"
        - "g5 = x[1]^2 - x[0]"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [3.0, 1.0]
design_variables:
  x: { lower: -50.0, upper: 50.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
  g3: { lower: 0.0 }
  g4: { lower: 0.0 }
  g5: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 2.0
  known_solution: { x: [1.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 23"

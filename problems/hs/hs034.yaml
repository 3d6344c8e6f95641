name: hs034
description: >
  Hock–Schittkowski problem 34: a linear objective with two exponential inequalities and bounds
  (Eckhardt). n = 3; 2 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -x[0]"
        - "g1 = x[1] - exp(x[0])"
        - "g2 = x[2] - exp(x[1])"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [0.0, 1.05, 2.9]
design_variables:
  x: { lower: 0.0, upper: [100.0, 100.0, 10.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -0.834032445247956
  known_solution: { x: [0.834032445247956, 2.302585092994046, 10.0] }
  reference: "Hock & Schittkowski (1981), problem 34"

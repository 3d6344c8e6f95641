name: hs019
description: >
  Hock–Schittkowski problem 19: a cubic objective on the crescent between two circles, with
  bounds. n = 2; 2 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 10)^3 + (x[1] - 20)^3"
        - "g1 = (x[0] - 5)^2 + (x[1] - 5)^2 - 100"
        - "g2 = -(x[1] - 5)^2 - (x[0] - 6)^2 + 82.81"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [20.1, 5.84]
design_variables:
  x: { lower: [13.0, 0.0], upper: 100.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -6961.81381
  known_solution: { x: [14.095, 0.84296079] }
  reference: "Hock & Schittkowski (1981), problem 19"

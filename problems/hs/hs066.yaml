name: hs066
description: >
  Hock–Schittkowski problem 66: a linear objective with two exponential inequalities and bounds
  (Eckhardt). n = 3; 2 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 0.2*x[2] - 0.8*x[0]"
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
  known_optimum: 0.5181632741
  known_solution: { x: [0.1841264879, 1.202167873, 3.327322322] }
  reference: "Hock & Schittkowski (1981), problem 66"

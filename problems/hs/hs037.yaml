name: hs037
description: >
  Hock–Schittkowski problem 37: maximizing a product of three variables between two parallel
  planes, with bounds (Box). n = 3; 2 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -x[0]*x[1]*x[2]"
        - "g1 = 72 - x[0] - 2*x[1] - 2*x[2]"
        - "g2 = x[0] + 2*x[1] + 2*x[2]"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [10.0, 10.0, 10.0]
design_variables:
  x: { lower: 0.0, upper: 42.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -3456.0
  known_solution: { x: [24.0, 12.0, 12.0] }
  reference: "Hock & Schittkowski (1981), problem 37"

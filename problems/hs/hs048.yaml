name: hs048
description: >
  Hock–Schittkowski problem 48: a convex quadratic with two linear equalities (Huang and
  Aggerwal). n = 5; 0 inequalities, 2 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 1)^2 + (x[1] - x[2])^2 + (x[3] - x[4])^2"
        - "h1 = x[0] + x[1] + x[2] + x[3] + x[4] - 5"
        - "h2 = x[2] - 2*(x[3] + x[4]) + 3"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [3.0, 5.0, -3.0, 2.0, -2.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0
  known_solution: { x: [1.0, 1.0, 1.0, 1.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 48"

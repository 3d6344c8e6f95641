name: hs047
description: >
  Hock–Schittkowski problem 47: a sum of powers of successive differences with three nonlinear
  equalities (Huang and Aggerwal). n = 5; 0 inequalities, 3 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[1] - x[2])^3 + (x[2] - x[3])^4 + (x[3] - x[4])^4"
        - "h1 = x[0] + x[1]^2 + x[2]^3 - 3"
        - "h2 = x[1] - x[2]^2 + x[3] - 1"
        - "h3 = x[0]*x[4] - 1"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [2.0, 1.4142135623730951, -1.0, 0.5857864376269049, 0.5]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
  h3: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0
  known_solution: { x: [1.0, 1.0, 1.0, 1.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 47"

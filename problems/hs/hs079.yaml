name: hs079
description: >
  Hock–Schittkowski problem 79: a sum of powers of successive differences with three nonlinear
  equalities (Betts). n = 5; 0 inequalities, 3 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 1)^2 + (x[0] - x[1])^2 + (x[1] - x[2])^2 + (x[2] - x[3])^4 + (x[3] - x[4])^4"
        - "h1 = x[0] + x[1]^2 + x[2]^3 - 2 - 3*sqrt(2)"
        - "h2 = x[1] - x[2]^2 + x[3] + 2 - 2*sqrt(2)"
        - "h3 = x[0]*x[4] - 2"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0, 2.0, 2.0]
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
  known_optimum: 0.0787768209
  known_solution: { x: [1.191127, 1.362603, 1.472818, 1.635017, 1.679081] }
  reference: "Hock & Schittkowski (1981), problem 79"

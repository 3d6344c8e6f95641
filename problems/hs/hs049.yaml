name: hs049
description: >
  Hock–Schittkowski problem 49: a sum of even powers with two linear equalities (Huang and
  Aggerwal). n = 5; 0 inequalities, 2 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[2] - 1)^2 + (x[3] - 1)^4 + (x[4] - 1)^6"
        - "h1 = x[0] + x[1] + x[2] + 4*x[3] - 7"
        - "h2 = x[2] + 5*x[4] - 6"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [10.0, 7.0, 2.0, -3.0, 0.8]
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
  reference: "Hock & Schittkowski (1981), problem 49"

name: hs046
description: >
  Hock–Schittkowski problem 46: a sum of even powers with two nonlinear equalities, one with a
  sine term (Huang and Aggerwal). n = 5; 0 inequalities, 2 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[2] - 1)^2 + (x[3] - 1)^4 + (x[4] - 1)^6"
        - "h1 = x[0]^2*x[3] + sin(x[3] - x[4]) - 1"
        - "h2 = x[1] + x[2]^4*x[3]^2 - 2"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [0.7071067811865476, 1.75, 0.5, 2.0, 2.0]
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
  reference: "Hock & Schittkowski (1981), problem 46"

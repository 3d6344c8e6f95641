name: hs050
description: >
  Hock–Schittkowski problem 50: a sum of squared and fourth-power successive differences with
  three linear equalities (Huang and Aggerwal). n = 5; 0 inequalities, 3 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[1] - x[2])^2 + (x[2] - x[3])^4 + (x[3] - x[4])^2"
        - "h1 = x[0] + 2*x[1] + 3*x[2] - 6"
        - "h2 = x[1] + 2*x[2] + 3*x[3] - 6"
        - "h3 = x[2] + 2*x[3] + 3*x[4] - 6"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [35.0, -31.0, 11.0, 5.0, -5.0]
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
  reference: "Hock & Schittkowski (1981), problem 50"

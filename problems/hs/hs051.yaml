name: hs051
description: >
  Hock–Schittkowski problem 51: a convex quadratic with three linear equalities (Huang and
  Aggerwal). n = 5; 0 inequalities, 3 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[1] + x[2] - 2)^2 + (x[3] - 1)^2 + (x[4] - 1)^2"
        - "h1 = x[0] + 3*x[1] - 4"
        - "h2 = x[2] + x[3] - 2*x[4]"
        - "h3 = x[1] - x[4]"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [2.5, 0.5, 2.0, -1.0, 0.5]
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
  reference: "Hock & Schittkowski (1981), problem 51"

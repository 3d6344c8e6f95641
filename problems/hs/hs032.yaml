name: hs032
description: >
  Hock–Schittkowski problem 32: a convex quadratic with one cubic inequality, one linear equality
  and nonnegativity (Evtushenko). n = 3; 1 inequality, 1 equality, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] + 3*x[1] + x[2])^2 + 4*(x[0] - x[1])^2"
        - "g1 = 6*x[1] + 4*x[2] - x[0]^3 - 3"
        - "h1 = 1 - x[0] - x[1] - x[2]"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [0.1, 0.7, 0.2]
design_variables:
  x: { lower: 0.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 1.0
  known_solution: { x: [0.0, 0.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 32"

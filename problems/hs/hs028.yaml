name: hs028
description: >
  Hock–Schittkowski problem 28: a convex quadratic with one linear equality. n = 3; 0
  inequalities, 1 equality, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] + x[1])^2 + (x[1] + x[2])^2"
        - "h1 = x[0] + 2*x[1] + 3*x[2] - 1"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [-4.0, 1.0, 1.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0
  known_solution: { x: [0.5, -0.5, 0.5] }
  reference: "Hock & Schittkowski (1981), problem 28"

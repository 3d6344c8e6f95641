name: hs009
description: >
  Hock–Schittkowski problem 9: a periodic trigonometric objective on a line through the origin
  (one linear equality). n = 2; 0 inequalities, 1 equality, no bounds. The solutions x* = (12k -
  3, 16k - 4) for every integer k are all optimal; no x* is recorded.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = sin(pi*x[0]/12)*cos(pi*x[1]/16)"
        - "h1 = 4*x[0] - 3*x[1]"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [0.0, 0.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -0.5
  reference: "Hock & Schittkowski (1981), problem 9"

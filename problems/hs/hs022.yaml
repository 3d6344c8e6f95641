name: hs022
description: >
  Hock–Schittkowski problem 22: a distance objective with one linear and one parabolic inequality,
  both active at the solution. n = 2; 2 inequalities, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 2)^2 + (x[1] - 1)^2"
        - "g1 = -x[0] - x[1] + 2"
        - "g2 = -x[0]^2 + x[1]"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 1.0
  known_solution: { x: [1.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 22"

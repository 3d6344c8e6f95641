name: hs039
description: >
  Hock–Schittkowski problem 39: a linear objective with two nonlinear equalities (Miele). n = 4; 0
  inequalities, 2 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -x[0]"
        - "h1 = x[1] - x[0]^3 - x[2]^2"
        - "h2 = x[0]^2 - x[1] - x[3]^2"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0, 2.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -1.0
  known_solution: { x: [1.0, 1.0, 0.0, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 39"

name: hs042
description: >
  Hock–Schittkowski problem 42: a distance objective with one linear and one circular equality
  (Brusch). n = 4; 0 inequalities, 2 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 1)^2 + (x[1] - 2)^2 + (x[2] - 3)^2 + (x[3] - 4)^2"
        - "h1 = x[0] - 2"
        - "h2 = x[2]^2 + x[3]^2 - 2"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [1.0, 1.0, 1.0, 1.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 13.857864376269049
  known_solution: { x: [2.0, 2.0, 0.848528137423857, 1.1313708498984762] }
  reference: "Hock & Schittkowski (1981), problem 42"

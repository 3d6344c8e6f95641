name: hs041
description: >
  Hock–Schittkowski problem 41: a product objective with one linear equality and bounds (Betts). n
  = 4; 0 inequalities, 1 equality, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 2 - x[0]*x[1]*x[2]"
        - "h1 = x[0] + 2*x[1] + 2*x[2] - x[3]"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0, 2.0]
design_variables:
  x: { lower: 0.0, upper: [1.0, 1.0, 1.0, 2.0] }
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 1.9259259259259258
  known_solution: { x: [0.6666666666666666, 0.3333333333333333, 0.3333333333333333, 2.0] }
  reference: "Hock & Schittkowski (1981), problem 41"

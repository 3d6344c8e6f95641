name: hs060
description: >
  Hock–Schittkowski problem 60: a sum of squares and a fourth power with one nonlinear equality
  and bounds (Betts). n = 3; 0 inequalities, 1 equality, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 1)^2 + (x[0] - x[1])^2 + (x[1] - x[2])^4"
        - "h1 = x[0]*(1 + x[1]^2) + x[2]^4 - 4 - 3*sqrt(2)"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0]
design_variables:
  x: { lower: -10.0, upper: 10.0 }
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0325682002
  known_solution: { x: [1.104859024, 1.196674194, 1.535262257] }
  reference: "Hock & Schittkowski (1981), problem 60"

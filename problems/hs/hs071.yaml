name: hs071
description: >
  Hock–Schittkowski problem 71: a cubic objective with one product inequality, one spherical
  equality and bounds (Bartholomew-Biggs). n = 4; 1 inequality, 1 equality, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]*x[3]*(x[0] + x[1] + x[2]) + x[2]"
        - "g1 = x[0]*x[1]*x[2]*x[3] - 25"
        - "h1 = x[0]^2 + x[1]^2 + x[2]^2 + x[3]^2 - 40"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [1.0, 5.0, 5.0, 1.0]
design_variables:
  x: { lower: 1.0, upper: 5.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 17.0140173
  known_solution: { x: [1.0, 4.7429994, 3.8211503, 1.3794082] }
  reference: "Hock & Schittkowski (1981), problem 71"

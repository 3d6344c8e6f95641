name: hs036
description: >
  Hock–Schittkowski problem 36: maximizing a product of three variables with one linear inequality
  and bounds. n = 3; 1 inequality, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -x[0]*x[1]*x[2]"
        - "g1 = 72 - x[0] - 2*x[1] - 2*x[2]"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [10.0, 10.0, 10.0]
design_variables:
  x: { lower: 0.0, upper: [20.0, 11.0, 42.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -3300.0
  known_solution: { x: [20.0, 11.0, 15.0] }
  reference: "Hock & Schittkowski (1981), problem 36"

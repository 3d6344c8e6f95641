name: hs029
description: >
  Hock–Schittkowski problem 29: maximizing the product of three variables inside an ellipsoid (one
  nonlinear inequality). n = 3; 1 inequality, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -x[0]*x[1]*x[2]"
        - "g1 = -x[0]^2 - 2*x[1]^2 - 4*x[2]^2 + 48"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [1.0, 1.0, 1.0]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -22.627416997969522
  known_solution: { x: [4.0, 2.8284271247461903, 2.0] }
  reference: "Hock & Schittkowski (1981), problem 29"

name: hs071
description: >
  Hock–Schittkowski problem 71: a four-variable cubic objective with one product inequality, one
  sphere equality and simple bounds (the IPOPT tutorial problem).
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]*x[3]*(x[0] + x[1] + x[2]) + x[2]"
        - "g1 = x[0]*x[1]*x[2]*x[3]"
        - "g2 = x[0]^2 + x[1]^2 + x[2]^2 + x[3]^2"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [1.0, 5.0, 5.0, 1.0]
design_variables:
  x: { lower: 1.0, upper: 5.0 }
objective: f
constraints:
  g1: { lower: 25.0 }
  g2: { equals: 40.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 17.0140173
  known_solution: { x: [1.0, 4.7429994, 3.8211503, 1.3794082] }
  reference: "Hock & Schittkowski (1981), problem 71"

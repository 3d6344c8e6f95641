name: hs018
description: >
  Hock–Schittkowski problem 18: a badly scaled quadratic with a hyperbola and a circle inequality
  and bounds. n = 2; 2 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 0.01*x[0]^2 + x[1]^2"
        - "g1 = x[0]*x[1] - 25"
        - "g2 = x[0]^2 + x[1]^2 - 25"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0]
design_variables:
  x: { lower: [2.0, 0.0], upper: 50.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 5.0
  known_solution: { x: [15.811388300841896, 1.5811388300841898] }
  reference: "Hock & Schittkowski (1981), problem 18"

name: hs031
description: >
  Hock–Schittkowski problem 31: a weighted squared norm with one hyperbolic inequality and bounds.
  n = 3; 1 inequality, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 9*x[0]^2 + x[1]^2 + 9*x[2]^2"
        - "g1 = x[0]*x[1] - 1"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [1.0, 1.0, 1.0]
design_variables:
  x: { lower: [-10.0, 1.0, -10.0], upper: [10.0, 10.0, 1.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 6.0
  known_solution: { x: [0.5773502691896258, 1.7320508075688772, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 31"

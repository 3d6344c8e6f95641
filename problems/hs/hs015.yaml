name: hs015
description: >
  Hock–Schittkowski problem 15: Rosenbrock's function with two nonlinear inequalities and an upper
  bound on x1; the minimum is the corner where x1*x2 = 1 and x1 = 0.5. n = 2; 2 inequalities, 0
  equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 100*(x[1] - x[0]^2)^2 + (1 - x[0])^2"
        - "g1 = x[0]*x[1] - 1"
        - "g2 = x[0] + x[1]^2"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [-2.0, 1.0]
design_variables:
  x: { upper: [0.5, .inf] }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 306.5
  known_solution: { x: [0.5, 2.0] }
  reference: "Hock & Schittkowski (1981), problem 15"

name: hs016
description: >
  Hock–Schittkowski problem 16: Rosenbrock's function with two nonlinear inequalities and bounds.
  n = 2; 2 inequalities, 0 equalities, bounds. From x0 a local method may stop at the local
  minimum f = 23.1447 on the bound x1 = -0.5.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 100*(x[1] - x[0]^2)^2 + (1 - x[0])^2"
        - "g1 = x[0] + x[1]^2"
        - "g2 = x[0]^2 + x[1]"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [-2.0, 1.0]
design_variables:
  x: { lower: [-0.5, -.inf], upper: [0.5, 1.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.25
  known_solution: { x: [0.5, 0.25] }
  reference: "Hock & Schittkowski (1981), problem 16"

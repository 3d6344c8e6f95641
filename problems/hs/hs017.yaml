name: hs017
description: >
  Hock–Schittkowski problem 17: Rosenbrock's function restricted to a thin region between two
  parabolas, with bounds. n = 2; 2 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 100*(x[1] - x[0]^2)^2 + (1 - x[0])^2"
        - "g1 = x[1]^2 - x[0]"
        - "g2 = x[0]^2 - x[1]"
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
  known_optimum: 1.0
  known_solution: { x: [0.0, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 17"

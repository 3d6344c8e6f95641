name: hs033
description: >
  Hock–Schittkowski problem 33: a cubic in x1 plus x3, over a cone and outside a sphere, with
  bounds. n = 3; 2 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 1)*(x[0] - 2)*(x[0] - 3) + x[2]"
        - "g1 = x[2]^2 - x[0]^2 - x[1]^2"
        - "g2 = x[0]^2 + x[1]^2 + x[2]^2 - 4"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [0.0, 0.0, 3.0]
design_variables:
  x: { lower: 0.0, upper: [.inf, .inf, 5.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -4.585786437626905
  known_solution: { x: [0.0, 1.4142135623730951, 1.4142135623730951] }
  reference: "Hock & Schittkowski (1981), problem 33"

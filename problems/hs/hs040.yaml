name: hs040
description: >
  Hock–Schittkowski problem 40: maximizing a product of four variables subject to three nonlinear
  equalities (Beltrami). n = 4; 0 inequalities, 3 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -x[0]*x[1]*x[2]*x[3]"
        - "h1 = x[0]^3 + x[1]^2 - 1"
        - "h2 = x[0]^2*x[3] - x[2]"
        - "h3 = x[3]^2 - x[1]"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [0.8, 0.8, 0.8, 0.8]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
  h3: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -0.25
  known_solution: { x: [0.7937005259840998, 0.7071067811865476, 0.5297315471796477, 0.8408964152537145] }
  reference: "Hock & Schittkowski (1981), problem 40"

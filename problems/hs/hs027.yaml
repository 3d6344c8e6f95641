name: hs027
description: >
  Hock–Schittkowski problem 27: a Rosenbrock-like objective in x1, x2 with an equality that
  couples them to x3. n = 3; 0 inequalities, 1 equality, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 0.01*(x[0] - 1)^2 + (x[1] - x[0]^2)^2"
        - "h1 = x[0] + x[2]^2 + 1"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.04
  known_solution: { x: [-1.0, 1.0, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 27"

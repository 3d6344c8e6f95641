name: hs006
description: >
  Hock–Schittkowski problem 6: a one-term least-squares objective with Rosenbrock's valley turned
  into an equality constraint. n = 2; 0 inequalities, 1 equality, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (1 - x[0])^2"
        - "h1 = 10*(x[1] - x[0]^2)"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [-1.2, 1.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0
  known_solution: { x: [1.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 6"

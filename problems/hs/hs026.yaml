name: hs026
description: >
  Hock–Schittkowski problem 26: a sum of a square and a fourth power with one nonlinear equality;
  the fourth power makes the objective very flat near the solution. n = 3; 0 inequalities, 1
  equality, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[1] - x[2])^4"
        - "h1 = (1 + x[1]^2)*x[0] + x[2]^4 - 3"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [-2.6, 2.0, 2.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0
  known_solution: { x: [1.0, 1.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 26"

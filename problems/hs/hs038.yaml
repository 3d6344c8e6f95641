name: hs038
description: >
  Hock–Schittkowski problem 38: Colville's (Wood's) four-variable function on a box. n = 4; 0
  inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 100*(x[1] - x[0]^2)^2 + (1 - x[0])^2 + 90*(x[3] - x[2]^2)^2 + (1 - x[2])^2 + 10.1*((x[1] - 1)^2 + (x[3] - 1)^2) + 19.8*(x[1] - 1)*(x[3] - 1)"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [-3.0, -1.0, -3.0, -1.0]
design_variables:
  x: { lower: -10.0, upper: 10.0 }
objective: f
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0
  known_solution: { x: [1.0, 1.0, 1.0, 1.0] }
  reference: "Hock & Schittkowski (1981), problem 38"

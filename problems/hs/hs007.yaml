name: hs007
description: >
  Hock–Schittkowski problem 7: a logarithmic objective minimized on a quartic closed curve (one
  nonlinear equality). n = 2; 0 inequalities, 1 equality, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = log(1 + x[0]^2) - x[1]"
        - "h1 = (1 + x[0]^2)^2 + x[1]^2 - 4"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -1.7320508075688772
  known_solution: { x: [0.0, 1.7320508075688772] }
  reference: "Hock & Schittkowski (1981), problem 7"

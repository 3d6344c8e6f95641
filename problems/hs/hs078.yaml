name: hs078
description: >
  Hock–Schittkowski problem 78: the product of five variables with three nonlinear equalities
  (Asaadi). n = 5; 0 inequalities, 3 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]*x[1]*x[2]*x[3]*x[4]"
        - "h1 = x[0]^2 + x[1]^2 + x[2]^2 + x[3]^2 + x[4]^2 - 10"
        - "h2 = x[1]*x[2] - 5*x[3]*x[4]"
        - "h3 = x[0]^3 + x[1]^3 + 1"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [-2.0, 1.5, 2.0, -1.0, -1.0]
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
  known_optimum: -2.9197
  known_solution: { x: [-1.717143, 1.595709, 1.827247, -0.7636413, -0.763645] }
  reference: "Hock & Schittkowski (1981), problem 78"

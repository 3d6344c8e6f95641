name: hs045
description: >
  Hock–Schittkowski problem 45: maximizing a product of five variables on the box 0 <= xi <= i. n
  = 5; 0 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 2 - x[0]*x[1]*x[2]*x[3]*x[4]/120"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0, 2.0, 2.0]
design_variables:
  x: { lower: 0.0, upper: [1.0, 2.0, 3.0, 4.0, 5.0] }
objective: f
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 1.0
  known_solution: { x: [1.0, 2.0, 3.0, 4.0, 5.0] }
  reference: "Hock & Schittkowski (1981), problem 45"

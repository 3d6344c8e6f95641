name: hs014
description: >
  Hock–Schittkowski problem 14: a distance objective with one ellipse inequality and one linear
  equality (Bracken and McCormick). n = 2; 1 inequality, 1 equality, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 2)^2 + (x[1] - 1)^2"
        - "g1 = -x[0]^2/4 - x[1]^2 + 1"
        - "h1 = x[0] - 2*x[1] + 1"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
  h1: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 1.393464980689302
  known_solution: { x: [0.8228756555322954, 0.9114378277661477] }
  reference: "Hock & Schittkowski (1981), problem 14"

name: hs063
description: >
  Hock–Schittkowski problem 63: a concave quadratic with one linear and one spherical equality and
  nonnegativity (Himmelblau). n = 3; 0 inequalities, 2 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 1000 - x[0]^2 - 2*x[1]^2 - x[2]^2 - x[0]*x[1] - x[0]*x[2]"
        - "h1 = 8*x[0] + 14*x[1] + 7*x[2] - 56"
        - "h2 = x[0]^2 + x[1]^2 + x[2]^2 - 25"
      variables: { x: { shape: [3] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0]
design_variables:
  x: { lower: 0.0 }
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 961.7151721
  known_solution: { x: [3.512118414, 0.2169881741, 3.552174034] }
  reference: "Hock & Schittkowski (1981), problem 63"

name: hs076
description: >
  Hock–Schittkowski problem 76: a convex quadratic with three linear inequalities and
  nonnegativity (Murtagh and Sargent). n = 4; 3 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]^2 + 0.5*x[1]^2 + x[2]^2 + 0.5*x[3]^2 - x[0]*x[2] + x[2]*x[3] - x[0] - 3*x[1] + x[2] - x[3]"
        - "g1 = 5 - x[0] - 2*x[1] - x[2] - x[3]"
        - "g2 = 4 - 3*x[0] - x[1] - 2*x[2] + x[3]"
        - "g3 = x[1] + 4*x[2] - 1.5"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [0.5, 0.5, 0.5, 0.5]
design_variables:
  x: { lower: 0.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
  g3: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -4.681818181
  known_solution: { x: [0.2727272727272727, 2.090909090909091, 0.0, 0.5454545454545454] }
  reference: "Hock & Schittkowski (1981), problem 76"

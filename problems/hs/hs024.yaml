name: hs024
description: >
  Hock–Schittkowski problem 24: a polynomial objective over a triangle given by three linear
  inequalities and nonnegativity. n = 2; 3 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = ((x[0] - 3)^2 - 9)*x[1]^3/(27*sqrt(3))"
        - "g1 = x[0]/sqrt(3) - x[1]"
        - "g2 = x[0] + sqrt(3)*x[1]"
        - "g3 = -x[0] - sqrt(3)*x[1] + 6"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [1.0, 0.5]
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
  known_optimum: -1.0
  known_solution: { x: [3.0, 1.7320508075688772] }
  reference: "Hock & Schittkowski (1981), problem 24"

name: hs044
description: >
  Hock–Schittkowski problem 44: an indefinite bilinear objective over a polytope of six linear
  inequalities and nonnegativity (Konno). n = 4; 6 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0] - x[1] - x[2] - x[0]*x[2] + x[0]*x[3] + x[1]*x[2] - x[1]*x[3]"
        - "g1 = 8 - x[0] - 2*x[1]"
        - "g2 = 12 - 4*x[0] - x[1]"
        - "g3 = 12 - 3*x[0] - 4*x[1]"
        - "g4 = 8 - 2*x[2] - x[3]"
        - "g5 = 8 - x[2] - 2*x[3]"
        - "g6 = 5 - x[2] - x[3]"
      variables: { x: { shape: [4] } }
    promotes: ["*"]
inputs:
  x: [0.0, 0.0, 0.0, 0.0]
design_variables:
  x: { lower: 0.0 }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
  g3: { lower: 0.0 }
  g4: { lower: 0.0 }
  g5: { lower: 0.0 }
  g6: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -15.0
  known_solution: { x: [0.0, 3.0, 0.0, 4.0] }
  reference: "Hock & Schittkowski (1981), problem 44"

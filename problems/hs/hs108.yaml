name: hs108
description: >
  Hock–Schittkowski problem 108: maximizing the area of a hexagon of unit diameter: a bilinear
  objective with thirteen quadratic inequalities (Himmelblau; Pearson). n = 9; 13 inequalities, 0
  equalities, bounds. The optimal hexagon is not unique (rotated and reflected copies are optimal
  too), so no x* is recorded.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -0.5*(x[0]*x[3] - x[1]*x[2] + x[2]*x[8] - x[4]*x[8] + x[4]*x[7] - x[5]*x[6])"
        - "g1 = 1 - x[2]^2 - x[3]^2"
        - "g2 = 1 - x[8]^2"
        - "g3 = 1 - x[4]^2 - x[5]^2"
        - "g4 = 1 - x[0]^2 - (x[1] - x[8])^2"
        - "g5 = 1 - (x[0] - x[4])^2 - (x[1] - x[5])^2"
        - "g6 = 1 - (x[0] - x[6])^2 - (x[1] - x[7])^2"
        - "g7 = 1 - (x[2] - x[4])^2 - (x[3] - x[5])^2"
        - "g8 = 1 - (x[2] - x[6])^2 - (x[3] - x[7])^2"
        - "g9 = 1 - x[6]^2 - (x[7] - x[8])^2"
        - "g10 = x[0]*x[3] - x[1]*x[2]"
        - "g11 = x[2]*x[8]"
        - "g12 = -x[4]*x[8]"
        - "g13 = x[4]*x[7] - x[5]*x[6]"
      variables: { x: { shape: [9] } }
    promotes: ["*"]
inputs:
  x: [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0]
design_variables:
  x: { lower: [-.inf, -.inf, -.inf, -.inf, -.inf, -.inf, -.inf, -.inf, 0.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
  g3: { lower: 0.0 }
  g4: { lower: 0.0 }
  g5: { lower: 0.0 }
  g6: { lower: 0.0 }
  g7: { lower: 0.0 }
  g8: { lower: 0.0 }
  g9: { lower: 0.0 }
  g10: { lower: 0.0 }
  g11: { lower: 0.0 }
  g12: { lower: 0.0 }
  g13: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -0.8660254038
  reference: "Hock & Schittkowski (1981), problem 108"

name: hs113
description: >
  Hock–Schittkowski problem 113: a ten-variable convex quadratic with three linear and five convex
  quadratic inequalities (Asaadi; Wong). n = 10; 8 inequalities, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0]^2 + x[1]^2 + x[0]*x[1] - 14*x[0] - 16*x[1] + (x[2] - 10)^2 + 4*(x[3] - 5)^2 + (x[4] - 3)^2 + 2*(x[5] - 1)^2 + 5*x[6]^2 + 7*(x[7] - 11)^2 + 2*(x[8] - 10)^2 + (x[9] - 7)^2 + 45"
        - "g1 = 105 - 4*x[0] - 5*x[1] + 3*x[6] - 9*x[7]"
        - "g2 = -10*x[0] + 8*x[1] + 17*x[6] - 2*x[7]"
        - "g3 = 8*x[0] - 2*x[1] - 5*x[8] + 2*x[9] + 12"
        - "g4 = -3*(x[0] - 2)^2 - 4*(x[1] - 3)^2 - 2*x[2]^2 + 7*x[3] + 120"
        - "g5 = -5*x[0]^2 - 8*x[1] - (x[2] - 6)^2 + 2*x[3] + 40"
        - "g6 = -0.5*(x[0] - 8)^2 - 2*(x[1] - 4)^2 - 3*x[4]^2 + x[5] + 30"
        - "g7 = -x[0]^2 - 2*(x[1] - 2)^2 + 2*x[0]*x[1] - 14*x[4] + 6*x[5]"
        - "g8 = 3*x[0] - 6*x[1] - 12*(x[8] - 8)^2 + 7*x[9]"
      variables: { x: { shape: [10] } }
    promotes: ["*"]
inputs:
  x: [2.0, 3.0, 5.0, 5.0, 1.0, 2.0, 7.0, 3.0, 6.0, 10.0]
design_variables:
  x: {}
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
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 24.3062091
  known_solution: { x: [2.171996, 2.363683, 8.773926, 5.095984, 0.9906548, 1.430574, 1.321644, 9.828726, 8.280092, 8.375927] }
  reference: "Hock & Schittkowski (1981), problem 113"

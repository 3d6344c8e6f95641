name: hs118
description: >
  Hock–Schittkowski problem 118: a fifteen-variable separable convex quadratic with linear ramp
  and demand inequalities and bounds (Bartholomew-Biggs). n = 15; 17 inequalities, 0 equalities,
  bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 2.3*x[0] + 0.0001*x[0]^2 + 1.7*x[1] + 0.0001*x[1]^2 + 2.2*x[2] + 0.00015*x[2]^2 + 2.3*x[3] + 0.0001*x[3]^2 + 1.7*x[4] + 0.0001*x[4]^2 + 2.2*x[5] + 0.00015*x[5]^2 + 2.3*x[6] + 0.0001*x[6]^2 + 1.7*x[7] + 0.0001*x[7]^2 + 2.2*x[8] + 0.00015*x[8]^2 + 2.3*x[9] + 0.0001*x[9]^2 + 1.7*x[10] + 0.0001*x[10]^2 + 2.2*x[11] + 0.00015*x[11]^2 + 2.3*x[12] + 0.0001*x[12]^2 + 1.7*x[13] + 0.0001*x[13]^2 + 2.2*x[14] + 0.00015*x[14]^2"
        - "g1 = x[3] - x[0] + 7"
        - "g2 = x[4] - x[1] + 7"
        - "g3 = x[5] - x[2] + 7"
        - "g4 = x[6] - x[3] + 7"
        - "g5 = x[7] - x[4] + 7"
        - "g6 = x[8] - x[5] + 7"
        - "g7 = x[9] - x[6] + 7"
        - "g8 = x[10] - x[7] + 7"
        - "g9 = x[11] - x[8] + 7"
        - "g10 = x[12] - x[9] + 7"
        - "g11 = x[13] - x[10] + 7"
        - "g12 = x[14] - x[11] + 7"
        - "g13 = x[0] + x[1] + x[2] - 60"
        - "g14 = x[3] + x[4] + x[5] - 50"
        - "g15 = x[6] + x[7] + x[8] - 70"
        - "g16 = x[9] + x[10] + x[11] - 85"
        - "g17 = x[12] + x[13] + x[14] - 100"
      variables: { x: { shape: [15] } }
    promotes: ["*"]
inputs:
  x: [20.0, 55.0, 15.0, 20.0, 60.0, 20.0, 20.0, 60.0, 20.0, 20.0, 60.0, 20.0, 20.0, 60.0, 20.0]
design_variables:
  x: { lower: [8.0, 43.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], upper: [21.0, 57.0, 16.0, 90.0, 120.0, 60.0, 90.0, 120.0, 60.0, 90.0, 120.0, 60.0, 90.0, 120.0, 60.0] }
objective: f
constraints:
  g1: { lower: 0.0, upper: 13.0 }
  g2: { lower: 0.0, upper: 14.0 }
  g3: { lower: 0.0, upper: 13.0 }
  g4: { lower: 0.0, upper: 13.0 }
  g5: { lower: 0.0, upper: 14.0 }
  g6: { lower: 0.0, upper: 13.0 }
  g7: { lower: 0.0, upper: 13.0 }
  g8: { lower: 0.0, upper: 14.0 }
  g9: { lower: 0.0, upper: 13.0 }
  g10: { lower: 0.0, upper: 13.0 }
  g11: { lower: 0.0, upper: 14.0 }
  g12: { lower: 0.0, upper: 13.0 }
  g13: { lower: 0.0 }
  g14: { lower: 0.0 }
  g15: { lower: 0.0 }
  g16: { lower: 0.0 }
  g17: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 664.82045
  known_solution: { x: [8.0, 49.0, 3.0, 1.0, 56.0, 0.0, 1.0, 63.0, 6.0, 3.0, 70.0, 12.0, 5.0, 77.0, 18.0] }
  reference: "Hock & Schittkowski (1981), problem 118"

name: hs106
description: >
  Hock–Schittkowski problem 106: a heat exchanger design problem: linear objective, three linear
  and three bilinear inequalities, badly scaled bounds (Avriel and Williams). n = 8; 6
  inequalities, 0 equalities, bounds. The published f* = 7049.330923 is about 1.2e-5 (relative)
  above the value modern solvers reach, 7049.2480.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[0] + x[1] + x[2]"
        - "g1 = 1 - 0.0025*(x[3] + x[5])"
        - "g2 = 1 - 0.0025*(x[4] + x[6] - x[3])"
        - "g3 = 1 - 0.01*(x[7] - x[4])"
        - "g4 = x[0]*x[5] - 833.33252*x[3] - 100*x[0] + 83333.333"
        - "g5 = x[1]*x[6] - 1250*x[4] - x[1]*x[3] + 1250*x[3]"
        - "g6 = x[2]*x[7] - 1250000 - x[2]*x[4] + 2500*x[4]"
      variables: { x: { shape: [8] } }
    promotes: ["*"]
inputs:
  x: [5000.0, 5000.0, 5000.0, 200.0, 350.0, 150.0, 225.0, 425.0]
# Scaling only (ref on x, scaler on the bilinear rows): the problem is unchanged, but SQP
# stalls on it unscaled because x ranges over [10, 10000] and g4..g6 over ~1e6.
design_variables:
  x: { lower: [100.0, 1000.0, 1000.0, 10.0, 10.0, 10.0, 10.0, 10.0], upper: [10000.0, 10000.0, 10000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0], ref: [10000.0, 10000.0, 10000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0] }
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
  g3: { lower: 0.0 }
  g4: { lower: 0.0, scaler: 1.0e-4 }
  g5: { lower: 0.0, scaler: 1.0e-4 }
  g6: { lower: 0.0, scaler: 1.0e-6 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 7049.330923
  known_solution: { x: [579.3167, 1359.943, 5110.071, 182.0174, 295.5985, 217.9799, 286.4162, 395.5979] }
  reference: "Hock & Schittkowski (1981), problem 106"

name: hs104
description: >
  Hock–Schittkowski problem 104: a signomial objective with six signomial inequalities (the last
  two bound the objective itself between 1 and 4.2) and bounds (Dembo). n = 8; 6 inequalities, 0
  equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 0.4*x[0]^0.67*x[6]^(-0.67) + 0.4*x[1]^0.67*x[7]^(-0.67) + 10 - x[0] - x[1]"
        - "g1 = 1 - 0.0588*x[4]*x[6] - 0.1*x[0]"
        - "g2 = 1 - 0.0588*x[5]*x[7] - 0.1*x[0] - 0.1*x[1]"
        - "g3 = 1 - 4*x[2]/x[4] - 2*x[2]^(-0.71)/x[4] - 0.0588*x[2]^(-1.3)*x[6]"
        - "g4 = 1 - 4*x[3]/x[5] - 2*x[3]^(-0.71)/x[5] - 0.0588*x[3]^(-1.3)*x[7]"
        - "g5 = 0.4*x[0]^0.67*x[6]^(-0.67) + 0.4*x[1]^0.67*x[7]^(-0.67) + 10 - x[0] - x[1] - 1"
        - "g6 = 4.2 - (0.4*x[0]^0.67*x[6]^(-0.67) + 0.4*x[1]^0.67*x[7]^(-0.67) + 10 - x[0] - x[1])"
      variables: { x: { shape: [8] } }
    promotes: ["*"]
inputs:
  x: [6.0, 3.0, 0.4, 0.2, 6.0, 6.0, 1.0, 0.5]
design_variables:
  x: { lower: 0.1, upper: 10.0 }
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
  known_optimum: 3.9511634396
  known_solution: { x: [6.465114, 2.232709, 0.6673975, 0.5957564, 5.932676, 5.527235, 1.013322, 0.4006682] }
  reference: "Hock & Schittkowski (1981), problem 104"

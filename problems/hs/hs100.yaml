name: hs100
description: >
  Hock–Schittkowski problem 100: a seven-variable polynomial objective with four polynomial
  inequalities (Asaadi). n = 7; 4 inequalities, 0 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 10)^2 + 5*(x[1] - 12)^2 + x[2]^4 + 3*(x[3] - 11)^2 + 10*x[4]^6 + 7*x[5]^2 + x[6]^4 - 4*x[5]*x[6] - 10*x[5] - 8*x[6]"
        - "g1 = 127 - 2*x[0]^2 - 3*x[1]^4 - x[2] - 4*x[3]^2 - 5*x[4]"
        - "g2 = 282 - 7*x[0] - 3*x[1] - 10*x[2]^2 - x[3] + x[4]"
        - "g3 = 196 - 23*x[0] - x[1]^2 - 6*x[5]^2 + 8*x[6]"
        - "g4 = -4*x[0]^2 - x[1]^2 + 3*x[0]*x[1] - 2*x[2]^2 - 5*x[5] + 11*x[6]"
      variables: { x: { shape: [7] } }
    promotes: ["*"]
inputs:
  x: [1.0, 2.0, 0.0, 4.0, 0.0, 1.0, 1.0]
design_variables:
  x: {}
objective: f
constraints:
  g1: { lower: 0.0 }
  g2: { lower: 0.0 }
  g3: { lower: 0.0 }
  g4: { lower: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 680.6300573
  known_solution: { x: [2.330499, 1.951372, -0.4775414, 4.365726, -0.624487, 1.038131, 1.594227] }
  reference: "Hock & Schittkowski (1981), problem 100"

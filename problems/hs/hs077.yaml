name: hs077
description: >
  Hock–Schittkowski problem 77: a sum of powers with two nonlinear equalities, one with a sine
  term (Betts). n = 5; 0 inequalities, 2 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - 1)^2 + (x[0] - x[1])^2 + (x[2] - 1)^2 + (x[3] - 1)^4 + (x[4] - 1)^6"
        - "h1 = x[0]^2*x[3] + sin(x[3] - x[4]) - 2*sqrt(2)"
        - "h2 = x[1] + x[2]^4*x[3]^2 - 8 - sqrt(2)"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0, 2.0, 2.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.24150513
  known_solution: { x: [1.166172, 1.182111, 1.380257, 1.506036, 0.6109203] }
  reference: "Hock & Schittkowski (1981), problem 77"

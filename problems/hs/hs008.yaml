name: hs008
description: >
  Hock–Schittkowski problem 8: a constant objective: find a point on the intersection of a circle
  and a hyperbola (two nonlinear equalities). n = 2; 0 inequalities, 2 equalities, no bounds. The
  objective is constant, so every one of the four feasible points is optimal; no x* is recorded.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = -1 + 0*x[0]"
        - "h1 = x[0]^2 + x[1]^2 - 25"
        - "h2 = x[0]*x[1] - 9"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [2.0, 1.0]
design_variables:
  x: {}
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -1.0
  reference: "Hock & Schittkowski (1981), problem 8"

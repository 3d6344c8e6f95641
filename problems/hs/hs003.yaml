name: hs003
description: >
  Hock–Schittkowski problem 3: a linear objective in x2 plus a tiny (1e-5) quadratic coupling
  term, with a lower bound on x2 that is active at the solution. n = 2; 0 inequalities, 0
  equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = x[1] + 1.0e-5*(x[1] - x[0])^2"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [10.0, 1.0]
design_variables:
  x: { lower: [-.inf, 0.0] }
objective: f
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0
  known_solution: { x: [0.0, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 3"

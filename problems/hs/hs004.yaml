name: hs004
description: >
  Hock–Schittkowski problem 4: a cubic in x1 plus a linear term in x2, minimized at the corner of
  its two lower bounds. n = 2; 0 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] + 1)^3/3 + x[1]"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [1.125, 0.125]
design_variables:
  x: { lower: [1.0, 0.0] }
objective: f
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 2.6666666666666665
  known_solution: { x: [1.0, 0.0] }
  reference: "Hock & Schittkowski (1981), problem 4"

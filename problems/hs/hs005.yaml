name: hs005
description: >
  Hock–Schittkowski problem 5: McCormick's function, a sine plus a quadratic, on a box whose
  bounds are inactive at the solution. n = 2; 0 inequalities, 0 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = sin(x[0] + x[1]) + (x[0] - x[1])^2 - 1.5*x[0] + 2.5*x[1] + 1"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [0.0, 0.0]
design_variables:
  x: { lower: [-1.5, -3.0], upper: [4.0, 3.0] }
objective: f
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: -1.9132229549810362
  known_solution: { x: [-0.5471975511965976, -1.5471975511965976] }
  reference: "Hock & Schittkowski (1981), problem 5"

name: hs053
description: >
  Hock–Schittkowski problem 53: Problem 51's quadratic under problem 52's equalities, with the
  bounds -10 <= xi <= 10 (Betts; Miele et al.). n = 5; 0 inequalities, 3 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (x[0] - x[1])^2 + (x[1] + x[2] - 2)^2 + (x[3] - 1)^2 + (x[4] - 1)^2"
        - "h1 = x[0] + 3*x[1]"
        - "h2 = x[2] + x[3] - 2*x[4]"
        - "h3 = x[1] - x[4]"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [2.0, 2.0, 2.0, 2.0, 2.0]
design_variables:
  x: { lower: -10.0, upper: 10.0 }
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
  h3: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 4.093023255813954
  known_solution: { x: [-0.7674418604651163, 0.2558139534883721, 0.627906976744186, -0.11627906976744186, 0.2558139534883721] }
  reference: "Hock & Schittkowski (1981), problem 53"

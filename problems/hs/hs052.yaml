name: hs052
description: >
  Hock–Schittkowski problem 52: a convex quadratic with three linear equalities and a nonzero
  optimum (Miele et al.). n = 5; 0 inequalities, 3 equalities, no bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = (4*x[0] - x[1])^2 + (x[1] + x[2] - 2)^2 + (x[3] - 1)^2 + (x[4] - 1)^2"
        - "h1 = x[0] + 3*x[1]"
        - "h2 = x[2] + x[3] - 2*x[4]"
        - "h3 = x[1] - x[4]"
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
  h3: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 5.326647564469914
  known_solution: { x: [-0.09455587392550144, 0.03151862464183381, 0.5157593123209169, -0.45272206303724927, 0.03151862464183381] }
  reference: "Hock & Schittkowski (1981), problem 52"

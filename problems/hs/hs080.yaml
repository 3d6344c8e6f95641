name: hs080
description: >
  Hock–Schittkowski problem 80: the exponential of the product of five variables with problem 78's
  three equalities and bounds (Powell). n = 5; 0 inequalities, 3 equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = exp(x[0]*x[1]*x[2]*x[3]*x[4])"
        - "h1 = x[0]^2 + x[1]^2 + x[2]^2 + x[3]^2 + x[4]^2 - 10"
        - "h2 = x[1]*x[2] - 5*x[3]*x[4]"
        - "h3 = x[0]^3 + x[1]^3 + 1"
      variables: { x: { shape: [5] } }
    promotes: ["*"]
inputs:
  x: [-2.0, 2.0, 2.0, -1.0, -1.0]
design_variables:
  x: { lower: [-2.3, -2.3, -3.2, -3.2, -3.2], upper: [2.3, 2.3, 3.2, 3.2, 3.2] }
objective: f
constraints:
  h1: { equals: 0.0 }
  h2: { equals: 0.0 }
  h3: { equals: 0.0 }
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0539498478
  known_solution: { x: [-1.717143, 1.595709, 1.827247, -0.7636413, -0.763645] }
  reference: "Hock & Schittkowski (1981), problem 80"

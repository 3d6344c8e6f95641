name: hs002
description: >
  Hock–Schittkowski problem 2: Rosenbrock's function with the lower bound x2 >= 1.5, which cuts
  off the unconstrained minimum and is active at the solution. n = 2; 0 inequalities, 0
  equalities, bounds.
components:
  - name: problem
    type: expr
    options:
      exprs:
        - "f = 100*(x[1] - x[0]^2)^2 + (1 - x[0])^2"
      variables: { x: { shape: [2] } }
    promotes: ["*"]
inputs:
  x: [-2.0, 1.0]
design_variables:
  x: { lower: [-.inf, 1.5] }
objective: f
driver: { type: mdf }
optimizer: { type: sqp, max_iterations: 200 }
metadata:
  known_optimum: 0.0504261879
  known_solution: { x: [1.224370749, 1.5] }
  reference: "Hock & Schittkowski (1981), problem 2"

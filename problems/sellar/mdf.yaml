name: sellar_mdf
description: >
  The Sellar MDF optimization from z = (5, 2), x = 1: SQP over z and x, with the coupled block
  of the two disciplines solved by Gauss–Seidel inside every evaluation and exact totals through
  it. OpenMDAO's reference optimum is f = 3.18339395 at z = (1.97763888, 0), x = 0.
components:
  - name: d1
    type: sellar.discipline1
    promotes: ["*"]
  - name: d2
    type: sellar.discipline2
    promotes: ["*"]
  - name: obj_cmp
    type: expr
    options:
      exprs: ["obj = x^2 + z[1] + y1 + exp(-y2)"]
      variables: { z: { shape: [2] } }
    promotes: ["*"]
  - name: con_cmp1
    type: expr
    options: { exprs: ["con1 = 3.16 - y1"] }
    promotes: ["*"]
  - name: con_cmp2
    type: expr
    options: { exprs: ["con2 = y2 - 24.0"] }
    promotes: ["*"]
inputs:
  z: [5.0, 2.0]
  x: 1.0
coupling:
  solver: { type: gauss_seidel, atol: 1.0e-12, rtol: 1.0e-12, max_iterations: 200 }
design_variables:
  z: { lower: [-10.0, 0.0], upper: [10.0, 10.0] }
  x: { lower: 0.0, upper: 10.0 }
objective: obj
constraints:
  con1: { upper: 0.0 }
  con2: { upper: 0.0 }
# the decomposition `--set driver.type=gauss_seidel` uses: the local variable x, then the shared
# variables z, each optimized with the other held. The order matters: z first makes con1 active
# at x = 1, after which no step in x alone stays feasible, and the sweeps stop at f = 4.19.
subproblems:
  - { name: local, design_variables: [x] }
  - { name: shared, design_variables: [z] }
# the hierarchy `--set driver.type=atc` uses: the two disciplines under a system element that
# owns z and x and the objective. Each discipline copies the shared variables and the coupling
# variable it reads, and answers with the one it computes.
atc:
  elements:
    - name: system
      components: [obj_cmp, con_cmp1, con_cmp2]
      design_variables: [z, x]
      objective: obj
      constraints: { con1: { upper: 0.0 }, con2: { upper: 0.0 } }
    - { name: discipline1, parent: system, components: [d1], links: [z, x, y2, y1] }
    - { name: discipline2, parent: system, components: [d2], links: [z, y1, y2] }
driver:
  type: mdf
optimizer:
  type: sqp
  max_iterations: 100
  tolerance: 1.0e-8

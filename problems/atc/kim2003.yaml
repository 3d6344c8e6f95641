name: kim2003
description: >
  The geometric-programming test problem of analytical target cascading: Kim, Michelena,
  Papalambros and Jiang, "Target cascading in optimal system design", J. Mech. Des. 125(3), 2003
  (statement as in ../shared/peers/openmdao/kim_atc_reference.py). Minimize z1² + z2² over 14
  positive variables with 4 equalities and 6 inequalities. The equalities are written here as
  the components that solve them (z1, z2, z3, z6 by their positive roots), so `mdf` sees 10
  design variables; `monolithic` with `explicit_outputs: variables` sees all 14 and the 4
  equalities. The `atc` hierarchy is the paper's two-level one: a system element over two
  subsystems that share z11. All-in-one optimum from z = 1 with z ≥ 1e-3: f = 17.588711908512.
components:
  - name: system_analysis
    type: expr
    options:
      exprs:
        - "z1 = sqrt(z3^2 + z4^-2 + z5^2)"
        - "z2 = sqrt(z5^2 + z6^2 + z7^2)"
        - "g1 = (z3^-2 + z4^2)*z5^-2"
        - "g2 = (z5^2 + z6^-2)*z7^-2"
    promotes: ["*"]
  - name: system_objective
    type: expr
    options: { exprs: ["f = z1^2 + z2^2"] }
    promotes: ["*"]
  - name: subsystem1
    type: expr
    options:
      exprs:
        - "z3 = sqrt(z8^2 + z9^-2 + z10^-2 + z11^2)"
        - "g3 = (z8^2 + z9^2)*z11^-2"
        - "g4 = (z8^-2 + z10^2)*z11^-2"
    promotes: ["*"]
  - name: subsystem2
    type: expr
    options:
      exprs:
        - "z6 = sqrt(z11^2 + z12^2 + z13^2 + z14^2)"
        - "g5 = (z11^2 + z12^-2)*z13^-2"
        - "g6 = (z11^2 + z12^2)*z14^-2"
    promotes: ["*"]
inputs: { z4: 1.0, z5: 1.0, z7: 1.0, z8: 1.0, z9: 1.0, z10: 1.0, z11: 1.0, z12: 1.0, z13: 1.0, z14: 1.0 }
design_variables:
  z4: { lower: 1.0e-3 }
  z5: { lower: 1.0e-3 }
  z7: { lower: 1.0e-3 }
  z8: { lower: 1.0e-3 }
  z9: { lower: 1.0e-3 }
  z10: { lower: 1.0e-3 }
  z11: { lower: 1.0e-3 }
  z12: { lower: 1.0e-3 }
  z13: { lower: 1.0e-3 }
  z14: { lower: 1.0e-3 }
objective: f
constraints:
  g1: { upper: 1.0 }
  g2: { upper: 1.0 }
  g3: { upper: 1.0 }
  g4: { upper: 1.0 }
  g5: { upper: 1.0 }
  g6: { upper: 1.0 }
atc:
  elements:
    - name: system
      components: [system_analysis, system_objective]
      design_variables: [z4, z5, z7]
      objective: f
      constraints: { g1: { upper: 1.0 }, g2: { upper: 1.0 } }
    - name: subsystem1
      parent: system
      components: [subsystem1]
      design_variables: [z8, z9, z10]
      constraints: { g3: { upper: 1.0 }, g4: { upper: 1.0 } }
      links: [z3, z11]
    - name: subsystem2
      parent: system
      components: [subsystem2]
      design_variables: [z12, z13, z14]
      constraints: { g5: { upper: 1.0 }, g6: { upper: 1.0 } }
      links: [z6, z11]
driver: { type: atc }
optimizer: { type: sqp, max_iterations: 200, tolerance: 1.0e-10 }
metadata:
  known_optimum: 17.588711908512
  reference: "../shared/peers/openmdao/kim_atc_reference.py (all-in-one SLSQP from z = 1, lb = 1e-3)"

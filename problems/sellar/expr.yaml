name: sellar_expr
description: >
  Sellar written entirely with `expr` components: the two disciplines are formulas too, so a
  user can pose a whole small coupled problem without writing Rust.
components:
  - name: d1
    type: expr
    options:
      exprs: ["y1 = z[0]^2 + z[1] + x - 0.2*y2"]
      variables: { z: { shape: [2], default: [5.0, 2.0] }, y1: { default: [1.0] } }
    promotes: ["*"]
  - name: d2
    type: expr
    options:
      exprs: ["y2 = sqrt(abs(y1)) + z[0] + z[1]"]
      variables: { z: { shape: [2], default: [5.0, 2.0] }, y2: { default: [1.0] } }
    promotes: ["*"]
  - name: functions
    type: expr
    options:
      exprs:
        - "obj = x^2 + z[1] + y1 + exp(-y2)"
        - "con1 = 3.16 - y1"
        - "con2 = y2 - 24.0"
      variables: { z: { shape: [2] } }
    promotes: ["*"]
inputs:
  z: [5.0, 2.0]
  x: 1.0
coupling:
  solver: { type: gauss_seidel, aitken: true, atol: 1.0e-12, rtol: 1.0e-12, max_iterations: 200 }
design_variables:
  z: { lower: [-10.0, 0.0], upper: [10.0, 10.0] }
  x: { lower: 0.0, upper: 10.0 }
objective: obj
constraints:
  con1: { upper: 0.0 }
  con2: { upper: 0.0 }
driver:
  type: mdf
optimizer:
  type: sqp
  max_iterations: 100
  tolerance: 1.0e-8

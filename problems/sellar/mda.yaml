name: sellar_mda
description: >
  The Sellar coupled analysis at z = (5, 2), x = 1 (OpenMDAO's reference start point), with
  the two disciplines in one coupled block solved by Gauss–Seidel.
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
  solver: { type: gauss_seidel, atol: 1.0e-10, rtol: 1.0e-10, max_iterations: 200 }
driver:
  type: analysis

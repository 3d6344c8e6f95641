name: sellar_discipline2
description: >
  Sellar's second discipline alone, y2 = √y1 + z1 + z2, with y1 an input: one scenario of
  gauss_seidel.yaml.
components:
  - { name: d2, type: sellar.discipline2, promotes: ["*"] }
inputs:
  z: [5.0, 2.0]
  y1: 1.0
driver: { type: analysis }

name: sellar_discipline1
description: >
  Sellar's first discipline alone, y1 = z1² + z2 + x − 0.2·y2, with y2 an input: one scenario
  of gauss_seidel.yaml.
components:
  - { name: d1, type: sellar.discipline1, promotes: ["*"] }
inputs:
  z: [5.0, 2.0]
  x: 1.0
  y2: 1.0
driver: { type: analysis }

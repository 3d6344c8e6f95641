name: sellar_scenarios
description: >
  The Sellar coupled analysis at z = (5, 2), x = 1 as a fixed point between two problem files,
  one discipline each: the gauss_seidel driver runs them in turn, passing y1 and y2 between
  them as quantities, until a sweep changes neither by more than 1e-10. It reaches the same
  y1 = 25.5883, y2 = 12.0585 as mda.yaml's coupled block, one level up.
quantities:
  z: [5.0, 2.0]
  x: 1.0
  y2: 1.0
driver: { type: gauss_seidel, max_iterations: 100, tolerance: 1.0e-10, coupling: [y1, y2] }
subproblems:
  - name: discipline1
    problem: discipline1.yaml
    set: { inputs.z: z, inputs.x: x, inputs.y2: y2 }
    results: { y1: outputs.y1 }
  - name: discipline2
    problem: discipline2.yaml
    set: { inputs.z: z, inputs.y1: y1 }
    results: { y2: outputs.y2 }
    derived: { obj: "x**2 + z[1] + y1 + exp(-y2)" }

name: srhale_propeller_point
description: >
  One operating point of the seed paper's Table 4 propeller (its initial design, optimized for
  the circular orbit): the night orbit at 18,288 m, about 30 m/s and 80 N over 4 propellers, so
  20 N each. The rotation rate that gives that thrust is found by sqp (the thrust as an
  equality, the shaft power as the objective, so the answer is the one root in range), and the
  first-order motor then gives the electrical power for a motor of Kv = 5 rad/s/V and I0 = 1 A.
  Blade-element momentum (CCBlade's method) on Eppler 212 polars from XFOIL, corrected for
  rotation and extrapolated to ±180°.
components:
  - { name: atmosphere, type: atmosphere.us76, promotes: ["*"] }
  - { name: propeller, type: propulsion.bem, promotes: ["*"] }
  - { name: motor, type: motor.dc_first_order, promotes: ["*"] }
  - { name: structure, type: propulsion.blade_structure, promotes: ["*"] }
inputs:
  # the paper's Table 4 blade (radius, chord in m; twist in rad from its degrees)
  r: [0.2000, 0.2889, 0.3778, 0.4666, 0.5555, 0.6444, 0.7333, 0.8221, 0.9110]
  chord: [0.0390, 0.2121, 0.2511, 0.2771, 0.2617, 0.2288, 0.1862, 0.0985, 0.0870]
  twist: { value: [66.95, 56.54, 49.08, 42.99, 38.37, 34.54, 31.69, 29.59, 27.26], units: deg }
  Rtip: 0.9555     # our reading of Table 4: stations at the centres of nine equal panels
  h: 18288.0
  V: 30.0
  alpha: 0.0
  omega: 100.0
  Kv: 5.0
  I0: 1.0
design_variables:
  omega: { lower: 20.0, upper: 400.0, ref: 100.0 }
objective: { name: P_shaft, ref: 1000.0 }
constraints:
  thrust: { equals: 20.0, ref: 20.0 }
connections:
  - { from: torque, to: motor.torque }
outputs: [thrust, torque, P_shaft, CT, CP, eta, J, P_propulsion, motor_efficiency, stress_ratio, blades_mass]
driver: { type: mdf }
optimizer: { type: sqp, tolerance: 1.0e-10 }

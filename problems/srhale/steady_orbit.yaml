name: srhale_steady_orbit
description: >
  The SRHALE aircraft's minimum-power level circular orbit of radius 3 km at 18,288 m
  (../shared/PAPER_MODELS.md), for a given mass (425 kg, issue #5's check case), with the
  actuator-disk propulsion (R = 2 m, η_m = 0.95) and the 250 W payload. The equilibrium is three
  equalities: no acceleration along the path, no change of flight-path angle, and the turn radius
  V/ψ̇ of the orbit. Issue #5 expects about V = 35.2 m/s, T = 100.5 N and P = 4.08 kW.
components:
  - { name: atmosphere, type: atmosphere.us76, promotes: ["*"] }
  - { name: aero, type: aero.srhale_wing, promotes: ["*"] }
  - { name: dynamics, type: dynamics.point_mass, promotes: ["*"] }
  - { name: propulsion, type: propulsion.actuator_disk, promotes: ["*"] }
  - name: orbit
    type: expr
    options:
      exprs:
        - "power = P_propulsion + payload_power"
        - "radius_error = V/psidot - radius"
      variables:
        payload_power: { units: W, default: [250.0] }
        radius: { units: m, default: [3000.0] }
        P_propulsion: { units: W }
        V: { units: m/s }
        psidot: { units: rad/s }
        power: { units: W }
        radius_error: { units: m }
    promotes: ["*"]
inputs:
  h: 18288.0
  gamma: 0.0
  psi: 0.0
  mass: 425.0
  payload_power: 250.0
  radius: 3000.0
  alpha: 0.05
  V: 33.0
  phi: 0.04
  thrust: 90.0
design_variables:
  alpha: { lower: -0.0872664626, upper: 0.1483529864 }   # −5° … 8.5°, the drag fit's range
  V: { lower: 15.0, upper: 80.0 }
  phi: { lower: 0.001, upper: 0.0872664626 }             # 0 < φ ≤ 5°
  thrust: { lower: 0.0, upper: 400.0, ref: 100.0 }
objective: { name: power, ref: 1000.0 }
constraints:
  Vdot: { equals: 0.0 }
  gammadot: { equals: 0.0 }
  radius_error: { equals: 0.0, ref: 100.0 }
driver: { type: mdf }
optimizer: { type: sqp, tolerance: 1.0e-10, max_iterations: 200 }

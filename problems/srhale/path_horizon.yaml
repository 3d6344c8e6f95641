name: srhale_path_horizon
description: >
  One horizon of the paper's path optimization (../shared/PAPER_MODELS.md, sub-problem 3) on the
  full SRHALE model: 75 steps of 15 s from the steady minimum-power orbit at h_min, at dawn on
  2017-12-21 over Albuquerque. The aircraft flies a point mass with the SG6043 wing, the sun from
  NREL's SPA with the clear-sky flux, GaAs panels on the tilted wing, four propellers of the
  paper's Table 4 blade through their CT(J), CP(J) curves (BEM on E212 polars) and Drela's motor.
  The controls are held over each 15 s step: angle of attack, bank, motor speed and the battery
  power. It maximizes the horizon's mean total energy (battery plus potential above h_min), with
  small penalties on control moves, subject to the dynamics (Radau IIA, degree 3, one element
  per step), 3 km from the centre, h_min ≤ h ≤ h_max, 0 ≤ CL ≤ 1.1, |φ|, |γ| ≤ 5°, the battery
  between empty and full, and no power deficit (P_total ≥ 0, surplus may be spilled). The mass
  (425 kg, 125 kg of it battery) and the motor constants are this problem's; the combined
  optimization sets them.
phase:
  transcription: { type: radau, segments: 75, order: 3 }
  duration: 1125.0
  # dawn at 18,288 m (geometric zenith 90°), 7.27 h local standard time
  initial_time: 26160.0
  components:
    - name: clock
      type: expr
      options:
        exprs: ["time_of_day = time"]
        variables: { time: { units: s }, time_of_day: { units: s } }
    - name: sun
      type: solar.position
      options: { latitude: 35.0, longitude: -106.6, height: 18288.0, date: [2017, 12, 21] }
    - { name: atmosphere, type: atmosphere.us76 }
    - { name: sky, type: solar.clear_sky, options: { date: [2017, 12, 21] } }
    - { name: attitude, type: solar.obliquity }
    - { name: panels, type: solar.panels }
    - { name: aero, type: aero.srhale_wing }
    - { name: dynamics, type: dynamics.point_mass }
    - name: propellers
      type: propulsion.propeller_curves
      # the optimizer's trial points may dive out of the CT(J) table; torque >= 0 keeps the
      # iterates inside it (CP crosses zero well before the table's end)
      options: { propellers: 4, outside: linear }
    - name: motor
      type: motor.dc_first_order
      options: { sizing: false }
      promotes: [torque, omega, Kv, I0, current]
    - name: bus
      type: expr
      options:
        exprs: ["P_propulsion = motors*P_one_motor"]
        variables:
          motors: { shape: [], default: [4.0] }
          P_one_motor: { units: W }
          P_propulsion: { units: W }
    - { name: power, type: energy.balance }
    - { name: battery, type: battery }
    - name: mission
      type: expr
      options:
        exprs:
          - "radius2 = (x^2 + y^2)/1.0e6"
          - "charge_room = (E_max - E_batt)/3.6e6"
          - "energy_mj = E_total/1.0e6"
        variables:
          x: { units: m }
          y: { units: m }
          E_max: { units: J, shape: [] }
          E_batt: { units: J }
          E_total: { units: J }
  # scaled as path_day.yaml (the speed at 30 m/s, the angles at 0.1 rad): this cold horizon
  # took 169 iterations against 287 unscaled (monotone barrier)
  states:
    x: { rate: xdot, initial: 3000.0, guess: "3000*cos(0.011693*(t - 26160))", units: m, ref: 1000.0 }
    y: { rate: ydot, initial: 0.0, guess: "3000*sin(0.011693*(t - 26160))", units: m, ref: 1000.0 }
    h: { rate: hdot, initial: 18288.0, lower: 18288.0, upper: 27432.0, guess: [18288.0], units: m, ref: 1000.0 }
    V: { rate: Vdot, initial: 35.08, lower: 10.0, upper: 100.0, guess: [35.08], units: m/s, ref: 30.0 }
    gamma: { rate: gammadot, initial: 0.0, lower: -0.0872664626, upper: 0.0872664626, guess: [0.0], units: rad, ref: 0.1 }
    psi: { rate: psidot, initial: 1.5707963268, guess: "pi/2 + 0.011693*(t - 26160)", units: rad }
    # 20 % of E_max = 125 kg · 300 Wh/kg
    E_batt: { rate: E_batt_dot, initial: 2.7e7, lower: 0.0, guess: [2.7e7], units: J, ref: 1.0e7 }
  controls:
    alpha: { hold: true, lower: -0.0872664626, upper: 0.1483529864, guess: [0.0449476], units: rad, ref: 0.1, rate_penalty: 1.0 }
    phi: { hold: true, lower: -0.0872664626, upper: 0.0872664626, guess: [0.0418], units: rad, ref: 0.1, rate_penalty: 1.0 }
    omega: { hold: true, lower: 10.0, upper: 250.0, guess: [90.0], units: rad/s, ref: 100.0, rate_penalty: 1.0e-6 }
    P_battery: { hold: true, guess: [4200.0], units: W, ref: 1000.0 }
  path_constraints:
    radius2: { upper: 9.0 }
    CL: { lower: 0.0, upper: 1.1 }
    P_total: { lower: 0.0, ref: 1000.0 }
    charge_room: { lower: 0.0, ref: 10.0 }
    # the propellers drive, they do not windmill to charge the battery
    torque: { lower: 0.0, ref: 10.0 }
  objective: { integral: energy_mj, maximize: true, ref: 1.0e5 }
inputs:
  ozone_column: 0.25      # atm-cm, above the aircraft (solar.clear_sky's SMARTS calibration)
  water_column: 0.0005    # cm of precipitable water
  mass: 425.0
  battery_mass: 125.0
  Kv: 2.0                 # rad/s per V
  I0: 1.0                 # A
connections:
  - { from: motor.P_propulsion, to: P_one_motor }
outputs: [E_total, soc, P_solar, P_propulsion, P_total, thrust, J, CL, current]
driver: { type: monolithic, initialize: analysis }
# the adaptive barrier, as path_day.yaml's horizons use (this is its first one): 107 iterations
# from the steady orbit against the monotone barrier's 197 (2026-12-14)
optimizer: { type: ipm, tolerance: 1.0e-8, max_iterations: 500, mu_strategy: adaptive }

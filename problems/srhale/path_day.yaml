name: srhale_path_day
description: >
  The paper's path optimization (../shared/PAPER_MODELS.md, sub-problem 3) over the whole day on
  the full SRHALE model, as path_horizon.yaml poses one horizon: 24 h from dawn on 2017-12-21 at
  15 s steps, solved as a receding horizon of 75-step horizons, keeping 10 steps and shifting
  10, each warm-started from the last. The first horizon starts from the steady orbit at h_min
  with the battery at 20 %. Shorten it for a quick check with
  `--set phase.duration=3000` (the steps stay 15 s). Standalone it flies the
  Table 4 propeller at 425 kg; combined_gauss_seidel.yaml sets the sized battery, the designed
  propeller and the total mass. The battery is an energy account with no lower bound, so a
  design that cannot last the night ends below zero and says so.
phase:
  transcription: { type: radau, step: 15.0, order: 3 }
  duration: 86400.0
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
      promotes: [torque, omega, Kv, I0, current, P_motor]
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
  # every variable scaled to order one (`ref`): with the speed at 30 m/s and the angles at 0.1 rad,
  # a 6 h chain took 9,164 iterations and 14,245 factorizations against 10,496 and 17,944
  # unscaled (either one alone gained nothing; the README's "Scaling the speed and the angles")
  states:
    x: { rate: xdot, initial: 3000.0, guess: "3000*cos(0.011693*(t - 26160))", units: m, ref: 1000.0 }
    y: { rate: ydot, initial: 0.0, guess: "3000*sin(0.011693*(t - 26160))", units: m, ref: 1000.0 }
    h: { rate: hdot, initial: 18288.0, lower: 18288.0, upper: 27432.0, guess: [18288.0], units: m, ref: 1000.0 }
    V: { rate: Vdot, initial: 35.08, lower: 10.0, upper: 100.0, guess: [35.08], units: m/s, ref: 30.0 }
    gamma: { rate: gammadot, initial: 0.0, lower: -0.0872664626, upper: 0.0872664626, guess: [0.0], units: rad, ref: 0.1 }
    psi: { rate: psidot, initial: 1.5707963268, guess: "pi/2 + 0.011693*(t - 26160)", units: rad }
    # 20 % of E_max = 125 kg · 300 Wh/kg. No lower bound: E_batt is the energy account, and a
    # design that cannot last the night ends below zero, as the baseline simulation does (the
    # deficit is the finding; metrics.replay and the combined file's min_battery_kwh show it)
    E_batt: { rate: E_batt_dot, initial: 2.7e7, guess: [2.7e7], units: J, ref: 1.0e7 }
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
outputs: [E_total, soc, P_solar, P_propulsion, P_total, thrust, J, CL, current, P_motor, zenith]
# the paper's four modes, read off the optimized path: a stretch under 15 minutes (a phugoid's
# swing) joins its neighbour
flight_modes:
  min_duration: 900.0
  # the instant the battery's account crosses zero: the aircraft would fly no further on it
  events: { battery_empty: "E_batt <= 0" }
  modes:
    - { name: night, when: ["zenith >= pi/2"] }
    - { name: climb, when: ["gamma >= 0.002", "h >= 18400"] }
    - { name: descent, when: ["gamma <= -0.002", "h >= 18400"] }
    - { name: charge }
# the accuracy check: the held controls flown again by RK4 at 20 sub-steps per 15 s step, the
# battery's power solved so that the surplus P_total follows the optimum's step means (the
# battery takes whatever the replayed flight really needs), started again from the
# collocation's states every 10 steps (a horizon's kept part: open loop over the day, the
# heading drifts by a radian and the panels then face the sun differently);
# metrics.replay has the differences, accumulated_difference the windows' sum.
# The same windows are flown again by an autopilot that tracks the plan (metrics.replay.tracked),
# as an aircraft flies a planned path: open loop, the 15 s steps leave the phugoid unresolved
# and the flight-path angle swings past its bound. Gains from the night orbit's linearization
# (V = 30 m/s, q·S/(m·V) ≈ 1.5 /s per rad of alpha, g/V ≈ 0.33 /s per rad of bank, 2.1 N of
# thrust per rad/s of omega on 373 kg):
# - alpha on gamma 0.33: the flight-path angle's error closed in about 2 s;
# - alpha on h 5.5e-4 per m: a height error closed in about 20 s, through gamma;
# - omega on V 8: a speed error closed in about 20 s;
# - phi on psi 0.6: a heading error closed in about 5 s.
# Envelope protection cuts a correction back where it would take CL past its 1.1 bound or slow
# the propeller into windmilling (torque below 0). The position is not
# tracked (the plan turns both ways, so no one gain on the radius holds it); the restarts every
# 10 steps, as the receding horizon plans again from where the aircraft is, bound its drift
driver:
  type: receding_horizon
  horizon: 75
  keep: 10
  shift: 10
  replay:
    substeps: 20
    solve: { P_total: P_battery }
    restart_every: 10
    track:
      alpha: { gains: { gamma: 0.33, h: 5.5e-4 }, protect: { CL: { upper: 1.1 } } }
      omega: { gains: { V: 8.0 }, protect: { torque: { lower: 0.0 } } }
      phi: { gains: { psi: 0.6 } }
# the adaptive barrier (IPOPT's quality function) halves the iterations of warm-started horizons
# here: 1,203 against 2,480 over the first 56 minutes (16 horizons), 15.5 s against 28 s
optimizer: { type: ipm, tolerance: 1.0e-8, max_iterations: 500, mu_strategy: adaptive }
metadata:
  quick_check: ["phase.duration=1500"]

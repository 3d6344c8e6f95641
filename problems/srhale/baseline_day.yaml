name: srhale_baseline_day
description: >
  The baseline the optimized path is compared with (../shared/PAPER_MODELS.md, sub-problem 3):
  orbit_day.yaml's steady orbit and mode logic flown on path_day.yaml's model, so that the two
  differ only in the path. The propulsion is the four Table 4 propellers through their CT(J),
  CP(J) curves and Drela's motor, with the motor speed solved for at every instant instead of
  the thrust; the mass, battery and motor constants are path_day's. The orbit holds the steady
  orbit's angle of attack at this propulsion (the minimum-power orbit of steady_orbit.yaml).
phase:
  transcription: { type: trapezoidal, step: 15.0 }
  duration: 86400.0
  # sunrise at 18,288 m (geometric zenith 90°), 7.27 h local standard time; see events.sunrise
  initial_time: 26160.0
  components:
    - name: clock
      type: expr
      options:
        exprs: ["time_of_day = time", "local_time_h = time/3600"]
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
      options: { propellers: 4 }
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
    - name: orbit
      type: expr
      options:
        exprs:
          - "turn_error = psidot*radius - V*cos(gamma)"
          - "distance = sqrt(x**2 + y**2)"
        variables:
          radius: { units: m, default: [3000.0] }
          psidot: { units: rad/s }
          V: { units: m/s }
          gamma: { units: rad }
          x: { units: m }
          y: { units: m }
          turn_error: { units: m/s }
          distance: { units: m }
    - name: report
      type: expr
      options:
        exprs:
          - "E_batt_kwh = E_batt/3.6e6"
          - "E_total_kwh = E_total/3.6e6"
          - "h_km = h/1000"
          - "gamma_deg = gamma*180/pi"
          - "zenith_deg = zenith*180/pi"
          - "captured_kwh = E_solar/3.6e6"
        variables:
          E_batt: { units: J }
          E_total: { units: J }
          h: { units: m }
          gamma: { units: rad }
          zenith: { units: rad }
          E_solar: { units: J }
  states:
    x: { rate: xdot, initial: 0.0, units: m }
    y: { rate: ydot, initial: -3000.0, units: m }
    h: { rate: hdot, initial: 18288.0, units: m, ref: 1.0e4 }
    psi: { rate: psidot, initial: 0.0, units: rad }
    # 20 % of E_max = 125 kg · 300 Wh/kg
    E_batt: { rate: E_batt_dot, initial: 2.7e7, units: J, ref: 1.0e8 }
    # the solar energy the panels deliver over the day
    E_solar: { rate: P_solar, initial: 0.0, units: J, ref: 1.0e8 }
  controls:
    alpha: { guess: [0.0449476], units: rad }
    V: { guess: [35.08], units: m/s }
    gamma: { guess: [0.0], units: rad }
    phi: { guess: [0.0418], units: rad }
    omega: { guess: [90.0], units: rad/s }
    P_battery: { guess: [4000.0], units: W }
  objective: { final: E_total }
inputs:
  # the columns above the aircraft, the clear-sky model's calibration on SMARTS (solar.clear_sky)
  ozone_column: 0.25      # atm-cm
  water_column: 0.0005    # cm of precipitable water
  mass: 425.0
  battery_mass: 125.0
  radius: 3000.0
  Kv: 2.0
  I0: 1.0
connections:
  - { from: motor.P_propulsion, to: P_one_motor }
outputs:
  [local_time_h, h_km, E_batt_kwh, E_total_kwh, captured_kwh, soc, P_solar, P_propulsion, P_total, gamma_deg,
   zenith_deg, distance]
simulation:
  initial_mode: charge
  events:
    sunrise: "zenith <= pi/2"
    sunset: "zenith >= pi/2"
    battery_empty: "E_batt <= 0"
  modes:
    # level at h_min at the orbit's α, the battery taking or giving what the balance leaves;
    # the day's orbit is `charge` (from sunrise), the night's is `night` (from the end of the
    # descent), so the modes follow the sun and not the sign of the battery's rate, which
    # changes around every circle at dawn as the wing banks toward and away from the sun
    charge:
      hold: { alpha: 0.0449476, gamma: 0.0 }
      solve: { Vdot: 0.0, gammadot: 0.0, turn_error: 0.0, P_total: 0.0 }
      transitions:
        - { when: "soc >= 1", to: climb }
        - { when: "zenith >= pi/2", to: night }
    night:
      hold: { alpha: 0.0449476, gamma: 0.0 }
      solve: { Vdot: 0.0, gammadot: 0.0, turn_error: 0.0, P_total: 0.0 }
      transitions:
        - { when: "zenith <= pi/2", to: charge }
    # battery full: every watt the panels give beyond the payload drives the propeller
    climb:
      hold: { alpha: 0.0449476, P_battery: 0.0 }
      solve: { Vdot: 0.0, gammadot: 0.0, turn_error: 0.0, P_total: 0.0 }
      transitions:
        - { when: "h >= 27432", to: cruise }
        - { when: "gamma <= 0", to: descent }
    cruise:
      hold: { alpha: 0.0449476, gamma: 0.0, P_battery: 0.0 }
      solve: { Vdot: 0.0, gammadot: 0.0, turn_error: 0.0 }
      transitions:
        - { when: "P_total <= 0", to: descent }
    descent:
      hold: { alpha: 0.0449476, P_battery: 0.0 }
      solve: { Vdot: 0.0, gammadot: 0.0, turn_error: 0.0, P_total: 0.0 }
      transitions:
        - { when: "h <= 18288", to: night }
        - { when: "thrust <= 0", to: glide }
    glide:
      hold: { alpha: 0.0449476 }
      solve: { Vdot: 0.0, gammadot: 0.0, turn_error: 0.0, P_total: 0.0, thrust: 0.0 }
      transitions:
        - { when: "h <= 18288", to: night }
plots:
  - { file: altitude.png, title: "Altitude, orbit day", x: local_time_h, y: [h_km],
      x_label: "local time, h", y_label: "altitude, km" }
  - { file: state_of_charge.png, title: "Battery state of charge", x: local_time_h, y: [soc],
      x_label: "local time, h", y_label: "state of charge" }
  - { file: ground_track.png, title: "Ground track", x: y, y: [x], x_label: "east, m",
      y_label: "north, m", equal_aspect: true }
  - { file: energy.png, title: "Battery and total energy", x: local_time_h,
      y: [E_batt_kwh, E_total_kwh], x_label: "local time, h", y_label: "energy, kWh" }
driver: { type: simulate, integrator: rk4 }

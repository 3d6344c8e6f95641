name: srhale_orbit_day
description: >
  The steady circular orbit (steady_orbit.yaml: 3 km radius, 425 kg, actuator-disk propulsion)
  flown for 24 h from sunrise at 18,288 m on 2017-12-21 over Albuquerque, integrated at 15 s
  (RK4) under the mode logic of ../shared/PAPER_MODELS.md: the orbit at h_min while the battery
  charges, a climb on full battery with all the surplus solar power, a cruise at h_max if it is
  reached, a powered descent once the sun can no longer hold the altitude, a zero-thrust glide
  when it cannot even carry the payload, and the night orbit at h_min on the battery. The flight
  is quasi-steady, as a trim simulation: V and γ are solved at every instant from the
  equilibrium (no acceleration along the path, no change of γ, the 3 km turn) at the steady
  orbit's angle of attack, so the lift coefficient stays at its minimum-power value at every
  altitude. The battery starts at 20 % charge. Its energy is allowed below zero, as the day's
  shortfall, and the instant it empties is reported as the event `battery_empty`.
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
    - { name: propulsion, type: propulsion.actuator_disk }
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
    thrust: { guess: [100.4], units: N }
    P_battery: { guess: [4000.0], units: W }
  objective: { final: E_total }
inputs:
  # the columns above the aircraft, the clear-sky model's calibration on SMARTS (solar.clear_sky)
  ozone_column: 0.25      # atm-cm
  water_column: 0.0005    # cm of precipitable water
  mass: 425.0
  battery_mass: 125.0
  radius: 3000.0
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
      hold: { alpha: 0.0449476, thrust: 0.0 }
      solve: { Vdot: 0.0, gammadot: 0.0, turn_error: 0.0, P_total: 0.0 }
      transitions:
        - { when: "h <= 18288", to: night }
plots:
  - { file: altitude.png, title: "Altitude, orbit day", x: local_time_h, y: [h_km],
      x_label: "local time, h", y_label: "altitude, km" }
  - { file: state_of_charge.png, title: "Battery state of charge", x: local_time_h, y: [soc],
      x_label: "local time, h", y_label: "state of charge" }
  - { file: ground_track.png, title: "Ground track", x: y, y: [x], x_label: "east, m",
      y_label: "north, m", equal_aspect: true }
  # each flight mode's ground track and path in the air (the paper's Fig. 6)
  - { file: ground_track_modes.png, title: "Ground track by flight mode (Fig. 6)", x: y, y: [x],
      by_mode: true, x_label: "east, m", y_label: "north, m", equal_aspect: true }
  - { file: path_3d.png, title: "The day's path by flight mode (Fig. 6)", kind: path3d, x: y,
      y: [x], z: h, by_mode: true, x_scale: 1.0e-3, y_scale: 1.0e-3, equal_aspect: true,
      x_label: "east, km", y_label: "north, km", z_label: "altitude, km" }
  - { file: energy.png, title: "Battery and total energy", x: local_time_h,
      y: [E_batt_kwh, E_total_kwh], x_label: "local time, h", y_label: "energy, kWh" }
driver: { type: simulate, integrator: rk4 }

name: srhale_solar_day
description: >
  The design day's sun, flux and panel power at 20 km over Albuquerque (the SMARTS reference's
  site and altitude, ../shared/reference/smarts/), on the 1-minute grid from local standard
  midnight of 2017-12-21, for level flight. The sun comes from NREL SPA (solar.position), the flux
  from the broadband clear-sky model (solar.clear_sky), the power from the GaAs panel fit. One
  state integrates the captured solar energy, so the run also reports the day's energy.
phase:
  transcription: { type: trapezoidal, segments: 1440 }
  duration: 86400.0
  initial_time: 0.0
  components:
    - name: clock
      type: expr
      options:
        exprs: ["time_of_day = time", "local_time_h = time/3600"]
        variables: { time: { units: s }, time_of_day: { units: s } }
    - name: sun
      type: solar.position
      options: { latitude: 35.0853, longitude: -106.6056, height: 20000.0, date: [2017, 12, 21] }
    - { name: atmosphere, type: atmosphere.us76 }
    - { name: sky, type: solar.clear_sky, options: { date: [2017, 12, 21] } }
    - { name: attitude, type: solar.obliquity }
    - { name: panels, type: solar.panels }
    - name: report
      type: expr
      options:
        exprs:
          - "zenith_deg = zenith*180/pi"
          - "azimuth_deg = 180 + atan2(-sin(azimuth), -cos(azimuth))*180/pi"
          - "dni_w_m2 = flux"
          - "captured_kwh = E_solar/3.6e6"
        variables:
          zenith: { units: rad }
          azimuth: { units: rad }
          flux: { units: W/m**2 }
          E_solar: { units: J }
  states:
    E_solar: { rate: P_solar, initial: 0.0, guess: [0.0, 4.0e8], units: J, ref: 1.0e8 }
  objective: { final: E_solar }
inputs:
  h: 20000.0
  psi: 0.0
  alpha: 0.0
  gamma: 0.0
  phi: 0.0
outputs: [local_time_h, zenith_deg, azimuth_deg, dni_w_m2, P_solar, captured_kwh]
driver: { type: monolithic }
optimizer: { type: ipm, tolerance: 1.0e-9 }

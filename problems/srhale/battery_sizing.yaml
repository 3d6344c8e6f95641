name: srhale_battery_sizing
description: >
  The paper's battery sizing (../shared/PAPER_MODELS.md, sub-problem 1): the battery mass that
  just fills when flown on the steady circular orbit, the total mass following it one for one.
  The orbit is baseline_day.yaml's, flown from sunrise to sunset on an uncapped battery that
  starts at 20 % of the capacity being sized; its peak charge is what the orbit can store. The
  battery that holds exactly that is m = peak / e, so the sizing is the fixed point
  m = peak(m) / e: a heavier battery stores more at the start (20 % of its capacity) and less
  over the day (the orbit costs more power), so the map contracts (factor about 0.2 − 0.4) and
  a few sweeps of gauss_seidel find it. This is the root of the paper's (E_max − stored)².
quantities:
  fixed_mass: 213.0            # kg, everything but battery and propulsion
  propulsion_mass: 40.0        # kg, from the propulsion design (combined_gauss_seidel.yaml)
  battery_mass: 127.0          # kg, where the fixed point starts
  specific_energy_wh_kg: 300.0 # Wh/kg
  # the propulsion (from propulsion_design.yaml in the combined run); null: baseline_day's
  CT_table: null
  CP_table: null
  Rtip: null
  Kv: null
  I0: null
driver: { type: gauss_seidel, max_iterations: 30, tolerance: 1.0e-5, coupling: [battery_mass] }
subproblems:
  - name: orbit
    problem: baseline_day.yaml
    set:
      phase.duration: 35400.0                 # sunrise (7.27 h) to past sunset (16.9 h)
      inputs.mass: "fixed_mass + battery_mass + propulsion_mass"
      inputs.battery_mass: 1.0e6              # a battery that never fills: the orbit never climbs
      phase.states.E_batt.initial: "0.2*battery_mass*specific_energy_wh_kg*3600"
      inputs.CT_table: CT_table
      inputs.CP_table: CP_table
      inputs.Rtip: Rtip
      inputs.Kv: Kv
      inputs.I0: I0
    results:
      stored_peak_kwh: "max(timeseries.E_batt_kwh)"
    derived:
      battery_mass: "stored_peak_kwh*1000/specific_energy_wh_kg"
      capacity_kwh: "battery_mass*specific_energy_wh_kg/1000"

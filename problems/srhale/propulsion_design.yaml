name: srhale_propulsion_design
description: >
  The paper's propulsion design (../shared/PAPER_MODELS.md, sub-problem 2): one fixed-pitch
  propeller and its motor, optimized over the operating points of a trajectory. The
  trajectory's (V, T) pairs are binned 10 × 10 by time share, bins under 0.35 % dropped
  (mission.vt_bins); each kept bin is an operating point at h_min with its own rotation rate,
  and the blade (chord and twist at the Table 4 stations, which scale with the tip radius), the
  tip radius and the motor's Kv and I0 are shared. The objective is the day's electrical energy,
  Σ weight·P_elec·24 h over the propellers, plus the energy-equivalent of the propulsion mass
  (mass times the battery's specific energy). Each bin's thrust is met, the blade's bending
  stress stays under the allowed, and the tip Mach number under 0.8. The motor is sized by its rated current and
  power, which the optimizer owns with every operating point under them (the peak itself
  would be a kink where the points tie). The design's CT(J) and
  CP(J) tables at h_min are outputs, for the trajectory's propeller curves. Standalone it is the
  first iteration's design, for the steady orbit (one bin).
components:
  # the trajectory: its nodes' times, speeds and total thrusts (nodes = its length)
  - name: trajectory
    type: expr
    nodes: 2
    options:
      exprs: ["time_out = day_time", "V_out = day_V", "thrust_out = day_thrust"]
      variables:
        day_time: { units: s }
        day_V: { units: m/s }
        day_thrust: { units: N }
        time_out: { units: s }
        V_out: { units: m/s }
        thrust_out: { units: N }
    promotes: [day_time, day_V, day_thrust]
  - name: bins
    type: mission.vt_bins
    nodes: 2
  - name: operating
    type: expr
    options:
      exprs:
        - "target = thrust_bins/propellers"
        - "r = r_fraction*Rtip"
      variables:
        thrust_bins: { units: N, shape: [30] }
        propellers: { default: [4.0] }
        target: { units: N }
        r_fraction: { shape: [9] }
        Rtip: { units: m }
        r: { units: m }
    promotes: [target, r, r_fraction, Rtip, propellers]
  - { name: atmosphere, type: atmosphere.us76, nodes: 30, promotes: ["*"] }
  - { name: propeller, type: propulsion.bem, nodes: 30, promotes: ["*"] }
  - name: motor
    type: motor.dc_first_order
    nodes: 30
    options: { sizing: true, rated: true }
    promotes: ["*"]
  - { name: structure, type: propulsion.blade_structure, nodes: 30, promotes: ["*"] }
  - { name: table, type: propulsion.performance_table, promotes: [r, chord, twist, Rtip, CT_table, CP_table, eta_table, J_table] }
  - name: design
    type: expr
    options:
      exprs:
        - "thrust_error = thrust - target"
        - "tip_mach = omega*Rtip/speed_of_sound"
        - "current_margin = I_rated - current"
        - "power_margin = P_rated - P_motor"
        - "propulsion_mass = propellers*(blades_mass + motor_mass + controller_mass)"
        - "day_energy = propellers*sum(bin_weights*P_propulsion)*day + propulsion_mass*specific_energy*3600"
        - "day_energy_mj = day_energy/1e6"
      variables:
        thrust: { units: N, shape: [30] }
        target: { units: N, shape: [30] }
        omega: { units: rad/s, shape: [30] }
        speed_of_sound: { units: m/s, shape: [30] }
        Rtip: { units: m }
        propellers: { default: [4.0] }
        blades_mass: { units: kg }
        motor_mass: { units: kg }
        controller_mass: { units: kg }
        bin_weights: { shape: [30] }
        P_propulsion: { units: W, shape: [30] }
        day: { units: s, default: [86400.0] }
        specific_energy: { default: [300.0] }   # Wh/kg, the battery's
        thrust_error: { units: N }
        I_rated: { units: A }
        current: { units: A, shape: [30] }
        P_rated: { units: W }
        P_motor: { units: W, shape: [30] }
        propulsion_mass: { units: kg }
        day_energy: { units: J }
    promotes: ["*"]
connections:
  - { from: trajectory.time_out, to: bins.time }
  - { from: trajectory.V_out, to: bins.V }
  - { from: trajectory.thrust_out, to: bins.thrust }
  - { from: bins.V_bins, to: V }
  - { from: bins.thrust_bins, to: operating.thrust_bins }
  - { from: bins.bin_weights, to: bin_weights }
inputs:
  # the steady orbit at 383 kg (steady_orbit.yaml's 35.2 m/s and 100.5 N at 425 kg, V ∝ √m and
  # T ∝ m at the orbit's lift coefficient), held all day
  day_time: [26160.0, 112560.0]
  day_V: [33.4, 33.4]
  day_thrust: [90.6, 90.6]
  h: 18288.0
  alpha: 0.0
  # the Table 4 stations as fractions of its tip radius, 0.9555 m
  r_fraction: [0.20931, 0.30235, 0.39539, 0.48833, 0.58137, 0.67441, 0.76745, 0.86039, 0.95343]
design_variables:
  chord: { initial: [0.0390, 0.2121, 0.2511, 0.2771, 0.2617, 0.2288, 0.1862, 0.0985, 0.0870],
           lower: 0.02, upper: 0.4, ref: 0.1 }
  twist: { initial: [1.16850, 0.98680, 0.85660, 0.75031, 0.66968, 0.60283, 0.55309, 0.51645, 0.47578],
           lower: 0.0, upper: 1.5 }
  Rtip: { initial: 0.9555, lower: 0.8, upper: 1.5 }
  Kv: { initial: 2.0, lower: 0.5, upper: 20.0 }
  I0: { initial: 1.0, lower: 0.1, upper: 10.0 }
  omega: { initial: 90.0, lower: 20.0, upper: 300.0, ref: 100.0 }
  # the motor's ratings: the optimizer owns them, and every operating point stays under them
  I_rated: { initial: 30.0, lower: 1.0, upper: 500.0, ref: 10.0 }
  P_rated: { initial: 1500.0, lower: 10.0, upper: 20000.0, ref: 1000.0 }
objective: { name: day_energy, ref: 1.0e8 }
constraints:
  thrust_error: { equals: 0.0, ref: 10.0 }
  stress_ratio: { upper: 1.0 }
  tip_mach: { upper: 0.8 }
  current_margin: { lower: 0.0, ref: 10.0 }
  power_margin: { lower: 0.0, ref: 1000.0 }
outputs: [propulsion_mass, R0, day_energy_mj, CT_table, CP_table, eta_table, J_table, P_propulsion, eta, J, CT, current, bins.bins_kept, bins.bin_weights, bins.V_bins, bins.thrust_bins]
driver: { type: mdf }
# sqp takes about 700 iterations (16 s) from Table 4 (1,320 and 35 s with `bfgs_restart: 0`,
# when its curvature model is never started over and the iterates crawl at 1e-3 of each step;
# a 21-bin design from a full-day path: 3,000 iterations, not converged, against 14 s); ipm with
# its quasi-Newton Hessian (mdf has no exact second derivatives) does not converge here
optimizer: { type: sqp, tolerance: 1.0e-8, max_iterations: 3000 }

name: srhale_combined_gauss_seidel
description: >
  The seed paper's combined optimization (../shared/PAPER_MODELS.md): battery sizing, then the
  propulsion design, then the receding-horizon path, then the steady-orbit baseline flown with
  the same design, repeated as a fixed point between the four problem files. Each runs its own
  driver (gauss_seidel over the orbit simulation, mdf by sqp, receding_horizon, simulate), and
  they exchange named quantities: the masses and the propulsion (CT(J), CP(J) tables, tip
  radius, Kv, I0) go forward, the trajectory's speed and thrust come back for the next
  propulsion design, and the end-of-day energies come out. The total mass is fixed + battery +
  propulsion, one for one. As in the paper, the first sweep's propeller is designed for the
  steady orbit. Shorten the day with `--set quantities.day_s=3000` (the steps stay 15 s).
quantities:
  fixed_mass: 213.0            # kg, everything but battery and propulsion
  # kg, where the battery sizing starts: 4 × (6.16 kg of Table 4 blades, propeller_point.yaml,
  # + 3.85 kg of motor at 27 A and Kv = 2 rad/s/V by the mass fit of PAPER_MODELS.md); the
  # propulsion design replaces it
  propulsion_mass: 40.0
  battery_mass: 127.0          # kg, the paper's first iteration, where the sizing starts
  specific_energy_wh_kg: 300.0
  day_s: 86400.0               # the flown day, from sunrise, at the files' 15 s steps
  # the path's transcription: Radau collocation of `order` on `elements` elements in each 15 s
  # step, the controls held across the step. At order 3 the flown path leaves its bounds
  # between the nodes (the flight-path angle to 17 degrees against 5, h_min by 21 m, in the
  # restarted replay's 150 s windows) and the replay corrects the day's energy by 0.2-0.8 %.
  # Order 4 (`--set quantities.order=4`) cut sweep 1's worst excursions by about half, at 2.9
  # times the path's cost (README, "Bounds between the nodes")
  order: 3
  elements: 1
  # points inside each element where the path's polynomials for the flight-path angle and the
  # altitude keep their bounds as well as at the nodes (0: the nodes only). Three cut the
  # whole day's tracked flight outside gamma's bound from 50 s to 17 s, at 1.3 times the
  # path's cost (README, "Bounds on the polynomial between the nodes")
  bound_points: 0
  # the trajectory the first propulsion design is for: the steady orbit at 383 kg, held all
  # day (propulsion_design.yaml's own default); the path replaces it
  design_nodes: 2
  design_time: [26160.0, 112560.0]
  design_V: [33.4, 33.4]
  design_thrust: [90.6, 90.6]
  propulsion_iterations: 3000  # sqp's limit on the propulsion design
  # the propulsion the design gives (null until it has run: the files' Table 4 propeller)
  CT_table: null
  CP_table: null
  Rtip: null
  chord: null                  # the blade's, at the Table 4 stations (the next design's start)
  twist: null
  Kv: null
  I0: null
  # the motor's ratings the design sized it for (its peak over the kept bins)
  I_rated: null
  P_rated: null
# the path's end-of-day energy repeats only to about 0.3 % when the mass moves by 1e-6
# (6.441, 6.419, 6.430 kWh over three sweeps of the shortened day, each receding horizon
# landing on a slightly different local optimum), so a tighter tolerance would chase that
driver:
  type: gauss_seidel
  max_iterations: 7
  tolerance: 1.0e-2
  coupling: [battery_mass, end_of_day_energy_kwh]
  timeseries_from: path
  # against the first sweep's steady orbit (the paper's 20.2 %, +2.36 h)
  summary:
    combined_gain_percent: >-
      100*(end_of_day_energy_kwh - first_baseline_end_of_day_energy_kwh)/battery_capacity_kwh
    flight_time_gain_h: >-
      (end_of_day_energy_kwh - first_baseline_end_of_day_energy_kwh)/(night_power_w/1000)
    open_loop_combined_gain_percent: >-
      100*(open_loop_end_of_day_energy_kwh - first_baseline_end_of_day_energy_kwh)/battery_capacity_kwh
    collocation_combined_gain_percent: >-
      100*(collocation_end_of_day_energy_kwh - first_baseline_end_of_day_energy_kwh)/battery_capacity_kwh
    battery_mass_kg: battery_mass
    # the final propulsion design, as one object
    propulsion.Kv: Kv              # rad/s/V
    propulsion.I0: I0              # A
    propulsion.R0: R0              # ohm
    propulsion.Rtip: Rtip          # m, the blade's tip radius
    propulsion.chord: chord        # m, at the Table 4 stations (scaled with Rtip)
    propulsion.twist: twist        # rad
    propulsion.mass_kg: propulsion_mass
subproblems:
  - name: battery
    problem: battery_sizing.yaml
    set:
      quantities.fixed_mass: fixed_mass
      quantities.propulsion_mass: propulsion_mass
      quantities.battery_mass: battery_mass
      quantities.specific_energy_wh_kg: specific_energy_wh_kg
      quantities.CT_table: CT_table
      quantities.CP_table: CP_table
      quantities.Rtip: Rtip
      quantities.Kv: Kv
      quantities.I0: I0
    results: { battery_mass: metrics.battery_mass }
    derived:
      total_mass: "fixed_mass + battery_mass + propulsion_mass"
      initial_charge_j: "0.2*battery_mass*specific_energy_wh_kg*3600"
      battery_capacity_kwh: "battery_mass*specific_energy_wh_kg/1000"
  - name: propulsion
    problem: propulsion_design.yaml
    set:
      components.trajectory.nodes: design_nodes
      components.bins.nodes: design_nodes
      inputs.day_time: design_time
      inputs.day_V: design_V
      inputs.day_thrust: design_thrust
      design_variables.omega.initial: 90.0
      # each sweep's design starts from the last sweep's (null in the first: Table 4's blade),
      # as a block Gauss-Seidel sub-solve starts from its last values; from Table 4 every
      # time, a late sweep's design could land on another local optimum (a 1.26 m blade among
      # 1.36-1.39 m ones) and keep the loop from settling in 7 sweeps (README)
      design_variables.chord.initial: chord
      design_variables.twist.initial: twist
      design_variables.Rtip.initial: Rtip
      design_variables.Kv.initial: Kv
      design_variables.I0.initial: I0
      design_variables.I_rated.initial: I_rated
      design_variables.P_rated.initial: P_rated
      optimizer.max_iterations: propulsion_iterations
    results:
      CT_table: outputs.CT_table
      CP_table: outputs.CP_table
      Rtip: design_variables.Rtip
      chord: design_variables.chord
      twist: design_variables.twist
      Kv: design_variables.Kv
      I0: design_variables.I0
      I_rated: design_variables.I_rated
      P_rated: design_variables.P_rated
      R0: "first(outputs.R0)"
      propulsion_mass: outputs.propulsion_mass
      propulsion_day_energy_mj: outputs.day_energy_mj
      bins_kept: outputs.bins.bins_kept
      # for the bin map (Fig. 2) and the efficiency curve (Fig. 12)
      bin_V: outputs.bins.V_bins
      bin_thrust: outputs.bins.thrust_bins
      bin_weights: outputs.bins.bin_weights
      J_table: outputs.J_table
      eta_table: outputs.eta_table
    derived:
      total_mass: "fixed_mass + battery_mass + propulsion_mass"
  - name: path
    problem: path_day.yaml
    set:
      phase.duration: day_s
      phase.transcription.order: order
      phase.transcription.elements: elements
      phase.states.gamma.bound_points: bound_points
      phase.states.h.bound_points: bound_points
      inputs.mass: total_mass
      inputs.battery_mass: battery_mass
      inputs.CT_table: CT_table
      inputs.CP_table: CP_table
      inputs.Rtip: Rtip
      inputs.Kv: Kv
      inputs.I0: I0
      phase.states.E_batt.initial: initial_charge_j
    results:
      end_of_day_energy_j: "last(finite(timeseries.E_total))"
      flown_until_s: metrics.flown_until_s
      flown_from_s: "first(timeseries.time)"
      design_time: timeseries.time
      design_V: timeseries.V
      design_thrust: timeseries.thrust
      design_nodes: "len(timeseries.time)"
      # the accuracy check: the same controls flown by RK4 (path_day.yaml's driver.replay),
      # restarted from the collocation every 10 steps, the windows' differences summed; and
      # the last window's own end difference
      replayed_energy_difference_j: metrics.replay.outputs.E_total.accumulated_difference
      last_window_energy_difference_j: metrics.replay.outputs.E_total.difference
      # the same windows flown by the autopilot that tracks the plan (path_day.yaml's
      # driver.replay.track), its corrections' energy included
      tracked_energy_difference_j: metrics.replay.tracked.outputs.E_total.accumulated_difference
      # the panels' mean power over the nodes, for the day's collected energy
      mean_solar_w: "mean(finite(timeseries.P_solar))"
      min_battery_j: "min(finite(timeseries.E_batt))"
      # the draw at the last flown node (the night orbit's), for the flight-time measure
      night_power_w: "last(finite(timeseries.P_battery))"
      night_speed_ms: "last(finite(timeseries.V))"
      night_thrust_n: "last(finite(timeseries.thrust))"
      flight_modes: metrics.flight_modes
      # when the battery's account crosses zero on the flown path (null if it never does)
      battery_empty_s: "first(metrics.flight_modes.events.battery_empty)"
      # the bounds the path leaves as flown, between the collocation nodes (the replay checks
      # them at every sub-step): time outside, and the largest excursion (negative: the margin)
      gamma_outside_s: metrics.replay.bounds.states.gamma.time_outside_s
      gamma_excursion_rad: metrics.replay.bounds.states.gamma.worst_excursion
      h_outside_s: metrics.replay.bounds.states.h.time_outside_s
      h_excursion_m: metrics.replay.bounds.states.h.worst_excursion
      radius_outside_s: metrics.replay.bounds.path_constraints.radius2.time_outside_s
      radius2_excursion_km2: metrics.replay.bounds.path_constraints.radius2.worst_excursion
      P_total_outside_s: metrics.replay.bounds.path_constraints.P_total.time_outside_s
      CL_outside_s: metrics.replay.bounds.path_constraints.CL.time_outside_s
      # the same, flown tracked, and the autopilot's largest corrections
      tracked_gamma_outside_s: metrics.replay.tracked.bounds.states.gamma.time_outside_s
      tracked_gamma_excursion_rad: metrics.replay.tracked.bounds.states.gamma.worst_excursion
      tracked_h_outside_s: metrics.replay.tracked.bounds.states.h.time_outside_s
      tracked_h_excursion_m: metrics.replay.tracked.bounds.states.h.worst_excursion
      tracked_radius_outside_s: metrics.replay.tracked.bounds.path_constraints.radius2.time_outside_s
      tracked_radius2_excursion_km2: metrics.replay.tracked.bounds.path_constraints.radius2.worst_excursion
      tracked_CL_outside_s: metrics.replay.tracked.bounds.path_constraints.CL.time_outside_s
      tracked_torque_outside_s: metrics.replay.tracked.bounds.path_constraints.torque.time_outside_s
      tracked_alpha_correction_rad: metrics.replay.tracked.tracking.alpha.max_abs_correction
      tracked_omega_correction_rad_s: metrics.replay.tracked.tracking.omega.max_abs_correction
      # the motor's peaks over the flown day, against the ratings the design sized it for
      peak_current_a: "max(finite(timeseries.current))"
      peak_motor_power_w: "max(finite(timeseries.P_motor))"
    derived:
      # the figure quoted is the one that flies (the issue's rule): the collocation's end of
      # day corrected by the tracked RK4 replay's summed window differences, the flight an
      # autopilot makes of the plan within its bounds. The one-element Radau step is 15 s,
      # about the phugoid's period: flown open loop, its controls swing the flight-path angle
      # past its bound, and that flight's figure is kept beside it, as is the collocation's
      collocation_end_of_day_energy_kwh: "end_of_day_energy_j/3.6e6"
      end_of_day_energy_kwh: "(end_of_day_energy_j + tracked_energy_difference_j)/3.6e6"
      open_loop_end_of_day_energy_kwh: "(end_of_day_energy_j + replayed_energy_difference_j)/3.6e6"
      min_battery_kwh: "min_battery_j/3.6e6"
      # above 1: the path flies the motor past what its mass was sized for (the design sizes
      # it at the kept bins' peak; the path has no rating constraint, as in the paper)
      peak_current_over_rated: "peak_current_a/I_rated"
      peak_power_over_rated: "peak_motor_power_w/P_rated"
      # the day's collected energy (about: a mean over the collocation nodes)
      solar_energy_kwh: "mean_solar_w*(flown_until_s - flown_from_s)/3.6e6"
      # the replay's error against the day's collected energy (the issue's 0.5 % rule) and
      # against the battery's capacity
      replay_error_percent: "100*replayed_energy_difference_j/3.6e6/solar_energy_kwh"
      replay_error_of_capacity_percent: "100*replayed_energy_difference_j/3.6e6/battery_capacity_kwh"
      tracked_replay_error_percent: "100*tracked_energy_difference_j/3.6e6/solar_energy_kwh"
  - name: baseline
    problem: baseline_day.yaml
    set:
      phase.duration: day_s
      inputs.mass: total_mass
      inputs.battery_mass: battery_mass
      inputs.CT_table: CT_table
      inputs.CP_table: CP_table
      inputs.Rtip: Rtip
      inputs.Kv: Kv
      inputs.I0: I0
      phase.states.E_batt.initial: initial_charge_j
    results:
      baseline_end_of_day_energy_kwh: "last(timeseries.E_total_kwh)"
      baseline_battery_empty_s: "first(metrics.events.battery_empty)"
      next_sunrise_s: "last(metrics.events.sunrise)"
    # the paper's gain (its Fig. 10) is the difference in end-of-day state of charge, in
    # points of the battery's capacity: 20.2 % of 134 kg at 300 Wh/kg is 8.1 kWh, its +2.36 h
    # at a 3.4 kW night draw
    derived:
      energy_gain_percent: >-
        100*(end_of_day_energy_kwh - baseline_end_of_day_energy_kwh)/battery_capacity_kwh
      open_loop_energy_gain_percent: >-
        100*(open_loop_end_of_day_energy_kwh - baseline_end_of_day_energy_kwh)/battery_capacity_kwh
      collocation_energy_gain_percent: >-
        100*(collocation_end_of_day_energy_kwh - baseline_end_of_day_energy_kwh)/battery_capacity_kwh
      # endurance: how long before the next sunrise each battery runs out, and how much later
      # the path's does than the orbit's (the flown counterpart of the paper's +2.36 h)
      battery_empty_before_sunrise_h: "(next_sunrise_s - battery_empty_s)/3600"
      baseline_battery_empty_before_sunrise_h: "(next_sunrise_s - baseline_battery_empty_s)/3600"
      battery_lasts_longer_h: "(battery_empty_s - baseline_battery_empty_s)/3600"
# the final sweep's path, as the paper's figures draw it (local standard time in hours)
plots:
  - { file: energy.png, title: "Total and battery energy (Fig. 7a)", x: time, x_scale: 2.77778e-4,
      y: [E_total, E_batt], y_scale: 2.77778e-7, x_label: "local time, h", y_label: "energy, kWh" }
  - { file: state_of_charge.png, title: "Battery state of charge (Fig. 7b)", x: time,
      x_scale: 2.77778e-4, y: [soc], x_label: "local time, h", y_label: "state of charge" }
  - { file: altitude.png, title: "Altitude (Fig. 8)", x: time, x_scale: 2.77778e-4, y: [h],
      y_scale: 1.0e-3, x_label: "local time, h", y_label: "altitude, km" }
  - { file: ground_track.png, title: "Ground track (Fig. 6)", x: y, y: [x], x_label: "east, m",
      y_label: "north, m", equal_aspect: true }
  # each flight mode's ground track and path in the air (the paper's Fig. 6)
  - { file: ground_track_modes.png, title: "Ground track by flight mode (Fig. 6)", x: y, y: [x],
      by_mode: true, x_label: "east, m", y_label: "north, m", equal_aspect: true }
  - { file: path_3d.png, title: "The day's path by flight mode (Fig. 6)", kind: path3d, x: y,
      y: [x], z: h, by_mode: true, x_scale: 1.0e-3, y_scale: 1.0e-3, equal_aspect: true,
      x_label: "east, km", y_label: "north, km", z_label: "altitude, km" }
  - { file: speed_thrust.png, title: "Speed and thrust", x: time, x_scale: 2.77778e-4,
      y: [V, thrust], x_label: "local time, h", y_label: "V, m/s; thrust, N" }
  # every sweep's path, as the paper's Fig. 7 draws its iterations
  - { file: energy_iterations.png, title: "Total energy, every sweep (Fig. 7a)", x: time,
      x_scale: 2.77778e-4, y: [E_total], y_scale: 2.77778e-7, each_iteration: true,
      x_label: "local time, h", y_label: "total energy, kWh" }
  - { file: state_of_charge_iterations.png, title: "State of charge, every sweep (Fig. 7b)",
      x: time, x_scale: 2.77778e-4, y: [soc], each_iteration: true, x_label: "local time, h",
      y_label: "state of charge" }
  # the final design's operating points: its trajectory's (V, T) bins, by time share
  - { file: bin_map.png, title: "(V, T) bins the final propeller is designed for (Fig. 2)",
      kind: scatter, source: metrics, x: bin_V, y: [bin_thrust], weights: bin_weights,
      x_label: "V, m/s", y_label: "total thrust, N" }
  # the final design's efficiency, shaded where the final path flies it
  - { file: propeller_efficiency.png, title: "Propeller efficiency against J, shaded by use (Fig. 12)",
      source: metrics, x: J_table, y: [eta_table], heat: J, x_label: "advance ratio J",
      y_label: "efficiency" }
metadata:
  # one sweep of a 25-minute day: every scenario runs once (tests/srhale.rs runs two)
  quick_check: ["quantities.day_s=1500", "driver.max_iterations=1"]

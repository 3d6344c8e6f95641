name: srhale_horizon_reference
description: >
  The simplified SRHALE receding-horizon subproblem of ../shared/peers/ocp/srhale_horizon.md, in
  that file's exact formulation (placeholder physics, not the paper's model): one 75-step, 15 s
  horizon (1125 s) from the steady minimum-power orbit at 18,288 m, Radau IIA degree 3 with one
  element per step, controls held per step, maximizing the time average of
  E_total = E + m g (h − 18288) in MJ. CasADi+IPOPT reaches 214.1120 MJ in 74 iterations on it.
  The atmosphere's two layers (isothermal to 20 km, +1 K/km above) are written exactly with
  min/max: p = p_iso(min(H, 20 km))·(216.65/T)^34.163195 with T = 216.65 + 0.001·max(H − 20 km, 0).
phase:
  transcription: { type: radau, segments: 75, order: 3 }
  duration: 1125.0
  components:
    # the same formulas as one model, split by discipline as the real SRHALE model is: each
    # component's second derivatives then take passes over its own few inputs only
    - name: atmosphere
      type: expr
      options:
        exprs:
          - "Hgp = 6356766*h/(6356766 + h)"
          - "Tatm = 216.65 + 0.001*max(Hgp - 20000, 0)"
          - "rho = 22632.06*exp(-0.03416319473631036*(min(Hgp, 20000) - 11000)/216.65)*(216.65/Tatm)^34.16319473631036/(287.0530720470647*Tatm)"
    - name: aero
      type: expr
      options:
        exprs:
          - "CL = 0.729 + 5.44*alpha"
          - "lift = 0.5*rho*V^2*60*CL"
          - "drag = 0.5*rho*V^2*60*(0.0085 + CL^2/(pi*30*0.98))"
    - name: kinematics
      type: expr
      options:
        exprs:
          - "xdot = V*cos(psi)*cos(gamma)"
          - "ydot = V*sin(psi)*cos(gamma)"
          - "hdot = V*sin(gamma)"
    - name: dynamics
      type: expr
      options:
        exprs:
          - "Vdot = (thrust - drag)/425.8 - 9.81*sin(gamma)"
          - "gammadot = (lift*cos(phi) - 425.8*9.81*cos(gamma))/(425.8*V)"
          - "psidot = lift*sin(phi)/(425.8*V*cos(gamma))"
    - name: panels
      type: expr
      options:
        exprs:
          - "mu = cos(pi/3)*cos(alpha + gamma)*cos(phi) - sin(pi/3)*(sin(alpha + gamma)*cos(phi)*cos(psi - pi) + sin(phi)*sin(psi - pi))"
    - name: energy
      type: expr
      options:
        exprs:
          - "Edot = 60*0.25*1000*max(mu, 0) - P_shed - thrust*V/0.8 - 250"
          - "radius2 = (x^2 + y^2)/1.0e6 - 9.0"
          - "mean_energy = (E + 425.8*9.81*(h - 18288))/1.0e6/1125"
  # the constants, bounds, start and guesses to full precision, as srhale_model.py and
  # srhale_orbit.py give them: the orbit flies at the angle of attack's upper bound (CL = 1.1),
  # so a bound rounded to 0.068199 moved the optimum in its eighth digit
  states:
    x: { rate: xdot, initial: 3000.0, guess: "3000*cos(0.011001770401075549*t)", ref: 1000.0 }
    y: { rate: ydot, initial: 0.0, guess: "3000*sin(0.011001770401075549*t)", ref: 1000.0 }
    h: { rate: hdot, initial: 18288.0, lower: 18288.0, upper: 27432.0, guess: [18288.0], ref: 1000.0 }
    V: { rate: Vdot, initial: 33.00531120322655, lower: 10.0, upper: 100.0, guess: [33.00531120322655] }
    gamma: { rate: gammadot, initial: 0.0, lower: -0.08726646259971647, upper: 0.08726646259971647, guess: [0.0] }
    psi: { rate: psidot, initial: 1.5707963267948966, guess: "pi/2 + 0.011001770401075549*t" }
    E: { rate: Edot, initial: 212.04e6, lower: 0.0, upper: 214.2e6, guess: "min(214.2e6, 212.04e6 + 3841.053519535296*t)", ref: 1.0e6 }
  controls:
    thrust: { hold: true, lower: 0.0, upper: 300.0, guess: [82.08112011543993], ref: 100.0 }
    alpha: { hold: true, lower: -0.13400735294117647, upper: 0.06819852941176473, guess: [0.06819852941176473] }
    phi: { hold: true, lower: -0.08726646259971647, upper: 0.08726646259971647, guess: [0.0369980790654356] }
    P_shed: { hold: true, lower: 0.0, guess: [0.0], ref: 1000.0 }
  path_constraints:
    # km² past the 3 km circle, as CasADi's script writes it: an interior point pushes a slack off
    # its bound by 1 % of the bound's size, so `x² + y² ≤ 9e6` (ref 1e6) is another NLP to it
    # (83 iterations against 72; README, "The same NLP, the same iterations")
    radius2: { upper: 0.0 }
  objective: { integral: mean_energy, maximize: true }
driver: { type: monolithic, initialize: analysis }
optimizer: { type: ipm, tolerance: 1.0e-8, max_iterations: 1000 }
metadata:
  known_optimum: 214.112
  reference: "../shared/peers/ocp/srhale_horizon.md §3: CasADi Radau3 sub 1, 214.1120 MJ, 74 IPOPT iterations"

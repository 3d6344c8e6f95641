name: regulator
description: >
  A scalar linear-quadratic regulator over 20 s: ẋ = u, x(0) = 1, minimize ∫(x² + u²) dt with the
  final state free. Its exact solution is x(t) = cosh(T − t)/cosh(T), u = −sinh(T − t)/cosh(T),
  with cost tanh(T). Solved here by receding horizons of 5 s kept for 1 s; a horizon's end
  effect decays like e^(−2(H − kept)), which bounds how far the chain may differ from the
  all-at-once solution (`--set driver.type=monolithic`).
phase:
  transcription: { type: radau, segments: 200, order: 3 }
  duration: 20.0
  components:
    - name: dynamics
      type: expr
      options:
        exprs: ["xdot = u", "L = x^2 + u^2"]
  states:
    x: { rate: xdot, initial: 1.0, guess: [1.0, 0.0] }
  controls:
    u: { guess: [-1.0, 0.0] }
  objective: { integral: L }
driver: { type: receding_horizon, horizon: 50, keep: 10, shift: 10 }
optimizer: { type: ipm, tolerance: 1.0e-10 }
metadata:
  known_optimum: 1.0
  reference: "analytic LQR solution: J* = tanh(20) = 1 − 8.5e-18"

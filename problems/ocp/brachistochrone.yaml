name: brachistochrone
description: >
  The brachistochrone: a bead slides without friction from (0, 10) to (10, 5) under gravity,
  starting at rest; find the wire angle θ(t) that minimizes the time of travel. The classic
  optimal-control test problem, in the formulation of the Dymos documentation (g = 9.80665 m/s²,
  θ between 0.01° and 179.9°, t_f between 0.5 and 10 s). The known optimum is t_f = 1.8016 s.
phase:
  transcription: { type: radau, segments: 10, order: 3 }
  duration: { lower: 0.5, upper: 10.0, initial: 2.0 }
  components:
    - name: eom
      type: expr
      options:
        exprs:
          - "xdot = v*sin(theta)"
          - "ydot = -v*cos(theta)"
          - "vdot = g*cos(theta)"
        variables:
          theta: { units: rad }
          g: { shape: [], default: [9.80665] }
  states:
    x: { rate: xdot, initial: 0.0, final: 10.0, guess: [0.0, 10.0] }
    y: { rate: ydot, initial: 10.0, final: 5.0, guess: [10.0, 5.0] }
    v: { rate: vdot, initial: 0.0, guess: [0.0, 9.9] }
  controls:
    theta: { lower: 0.01, upper: 179.9, units: deg, guess: [5.0, 100.5] }
  objective: { final: time }
inputs:
  g: 9.80665
driver: { type: monolithic, initialize: defaults }
optimizer: { type: ipm, tolerance: 1.0e-8 }
metadata:
  known_optimum: 1.8016
  reference: "Dymos documentation, brachistochrone example; t_f* = 1.8016 s"

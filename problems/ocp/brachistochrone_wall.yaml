name: brachistochrone_wall
description: >
  The brachistochrone with a floor and a smooth wire: the bead may not drop below y = 5 (the
  free optimum dips to about 4.83 before climbing to the end point), a path constraint, and the
  wire angle's rate is penalized by 3.05e-8·∫θ̇² dt with θ in degrees (1e-4 with θ in radians).
  Otherwise as problems/ocp/brachistochrone.yaml.
phase:
  transcription: { type: radau, segments: 20, order: 3 }
  duration: { lower: 0.5, upper: 10.0, initial: 2.0 }
  components:
    - name: eom
      type: expr
      options:
        exprs:
          - "xdot = v*sin(theta)"
          - "ydot = -v*cos(theta)"
          - "vdot = g*cos(theta)"
          - "depth = 5.0 - y"
        variables:
          theta: { units: rad }
          g: { shape: [], default: [9.80665] }
  states:
    x: { rate: xdot, initial: 0.0, final: 10.0, guess: [0.0, 10.0] }
    y: { rate: ydot, initial: 10.0, final: 5.0, guess: [10.0, 5.0] }
    v: { rate: vdot, initial: 0.0, guess: [0.0, 9.9] }
  controls:
    theta: { lower: 0.01, upper: 179.9, units: deg, guess: [5.0, 100.5], rate_penalty: 3.05e-8 }
  path_constraints:
    depth: { upper: 0.0 }
  objective: { final: time }
inputs:
  g: 9.80665
driver: { type: monolithic, initialize: defaults }
optimizer: { type: ipm, tolerance: 1.0e-8 }

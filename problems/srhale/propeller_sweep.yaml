name: srhale_propeller_sweep
description: >
  The seed paper's Table 4 propeller swept over the advance ratio J = V/(nD) at 18,288 m and a
  fixed rotation rate: efficiency, CT and CP against J, like the paper's Figure 12. The
  propeller is vectorized over 36 operating points (nodes) and run once (analysis); the table
  and the plots are written beside the report.
components:
  - { name: atmosphere, type: atmosphere.us76, nodes: 36, promotes: ["*"] }
  - name: advance
    type: expr
    options:
      exprs: ["V = J_sweep*omega/(2*pi)*2*Rtip"]
      variables:
        J_sweep: { shape: [36] }
        omega: { units: rad/s, shape: [36] }
        Rtip: { units: m }
        V: { units: m/s }
    promotes: ["*"]
  - { name: propeller, type: propulsion.bem, nodes: 36, promotes: ["*"] }
inputs:
  r: [0.2000, 0.2889, 0.3778, 0.4666, 0.5555, 0.6444, 0.7333, 0.8221, 0.9110]
  chord: [0.0390, 0.2121, 0.2511, 0.2771, 0.2617, 0.2288, 0.1862, 0.0985, 0.0870]
  twist: { value: [66.95, 56.54, 49.08, 42.99, 38.37, 34.54, 31.69, 29.59, 27.26], units: deg }
  Rtip: 0.9555
  h: 18288.0
  alpha: 0.0
  omega: 80.0
  J_sweep: [0.2, 0.24, 0.28, 0.32, 0.36, 0.4, 0.44, 0.48, 0.52, 0.56, 0.6, 0.64, 0.68, 0.72,
            0.76, 0.8, 0.84, 0.88, 0.92, 0.96, 1.0, 1.04, 1.08, 1.12, 1.16, 1.2, 1.24, 1.28,
            1.32, 1.36, 1.4, 1.44, 1.48, 1.52, 1.56, 1.6]
outputs: [J, eta, CT, CP, thrust, P_shaft, V]
plots:
  - { file: efficiency.png, title: "Table 4 propeller at 18,288 m: efficiency", x: J, y: [eta],
      x_label: "advance ratio J", y_label: "efficiency" }
  - { file: coefficients.png, title: "Table 4 propeller at 18,288 m: CT and CP", x: J,
      y: [CT, CP], x_label: "advance ratio J", y_label: "coefficient" }
driver: { type: analysis }

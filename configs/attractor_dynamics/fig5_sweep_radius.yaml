# Fig 5 over the robot radius R (eq 20; not given): 0.10 ... 0.30 m (the time simulations use 0.2 m).
extends: _fig5_sweep.yaml
description: Fig-5 regimes and thresholds over the robot radius R = 0.10 ... 0.30 m.
sweep:
  grid: {analysis.heading.nlad.sensors.robot_radius: [0.1, 0.15, 0.2, 0.25, 0.3]}
figures:
  - type: threshold_sweep
    id: fig5_sweep_radius
    parameter: analysis.heading.nlad.sensors.robot_radius
    caption: "Fig-5 robustness (not in the paper): the measured transition distances over the robot radius R (0.10-0.30 m); grey bands: the paper's 65 and 20 cm +- 2.5 cm; hollow markers: not the paper's 1+1 / 2+2 / 1+1."
expect:
  - {kind: paper, figure: fig5_sweep_radius, metric: regimes.paper_picture, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller. From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers. Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The three regimes 1+1 > 2+2 > 1+1 appear over at least half of the R range"}
  - {kind: check, figure: fig5_sweep_radius, metric: thresholds.lower, op: approx, value: 0.20, abs: 0.025, over: rate,
     min_rate: 0.5,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The near transition lies within 2.5 cm of 20 cm over at least half of the R range",
     note: "With the selected ring (see fig5_nlad.yaml), hence a check; the 50 % is not the paper's. Measured 0.130, 0.166, 0.191, 0.207, 0.214 m for R = 0.10 ... 0.30 m (3 of 5 within 2.5 cm)."}

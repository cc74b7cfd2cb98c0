# Fig 5 over the sensors' sensitivity angle dtheta (eq 20; not given): 36 ... 72 deg, i.e. from contiguous
# cones (1.0 x the 36 deg spacing) to cones seen twice everywhere (2.0 x); the default is 54 deg.
extends: _fig5_sweep.yaml
description: Fig-5 regimes and thresholds over the sensor cone dtheta = 36 ... 72 deg.
sweep:
  grid: {analysis.heading.nlad.sensors.dtheta_deg: [36.0, 42.0, 48.0, 54.0, 60.0, 66.0, 72.0]}
figures:
  - type: threshold_sweep
    id: fig5_sweep_dtheta
    parameter: analysis.heading.nlad.sensors.dtheta_deg
    caption: "Fig-5 robustness (not in the paper): the measured transition distances over the sensor cone dtheta (36-72 deg); grey bands: the paper's 65 and 20 cm +- 2.5 cm; hollow markers: not the paper's 1+1 / 2+2 / 1+1."
expect:
  - {kind: paper, figure: fig5_sweep_dtheta, metric: regimes.paper_picture, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller. From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers. Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The three regimes 1+1 > 2+2 > 1+1 appear over at least half of the dtheta range"}
  - {kind: check, figure: fig5_sweep_dtheta, metric: pitchfork.supercritical, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "A pitch-fork (supercritical) bifurcation occurred",
     claim: "The far transition is a supercritical pitchfork over at least half of the dtheta range",
     note: "Algebra (issue 21): at lambda = lambda_t the cubic coefficient lambda_t (1/6 - 1/(2 sigma^2)) is negative for every sigma < sqrt(3) rad, and eq 20 keeps sigma < pi/2: supercritical for every parameter set."}
  - {kind: finding, figure: fig5_sweep_dtheta, metric: thresholds.lower, op: approx, value: 0.20, abs: 0.025, over: rate,
     max_rate: 0.29,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The near transition lies within 2.5 cm of 20 cm at no more than 2 of the 7 cone angles",
     note: "Measured: near transition 0.143, 0.191, 0.238, 0.284, 0.327 m at dtheta = 48, 54, 60, 66, 72 deg (none at 36 and 42 deg: only 1+1 > 2+2), so 20 cm +- 2.5 cm holds at 54 deg only (1/7): the paper's 20 cm is a property of the cone, which the paper does not give."}

# Fig 5 over the sensor layout ("n low-level distance sensors"; neither n nor the cones are given):
# rings of 6, 8, 10, 12, 16 sensors, cones 1.25, 1.5, 1.75 x their spacing (the default: 10 x 1.5).
extends: _fig5_sweep.yaml
description: Fig-5 regimes and thresholds over the sensor count and cone/spacing ratio.
sweep:
  grid: {analysis.heading.nlad.sensors.count: [6, 8, 10, 12, 16],
         analysis.heading.nlad.sensors.cone_to_spacing: [1.25, 1.5, 1.75]}
figures:
  - type: threshold_sweep
    id: fig5_sweep_sensors
    parameter: analysis.heading.nlad.sensors.count
    series: analysis.heading.nlad.sensors.cone_to_spacing
    caption: "Fig-5 robustness (not in the paper): the measured transition distances over the sensor count (6-16), one line per cone/spacing ratio; grey bands: the paper's 65 and 20 cm +- 2.5 cm; hollow markers: not the paper's 1+1 / 2+2 / 1+1."
expect:
  - {kind: paper, figure: fig5_sweep_sensors, metric: regimes.paper_picture, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller. From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers. Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The three regimes 1+1 > 2+2 > 1+1 appear over at least half of the 15 sensor layouts"}
  - {kind: check, figure: fig5_sweep_sensors, metric: pitchfork.supercritical, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "A pitch-fork (supercritical) bifurcation occurred",
     claim: "The far transition is a supercritical pitchfork over at least half of the 15 sensor layouts",
     note: "Algebra (issue 21): at lambda = lambda_t the cubic coefficient lambda_t (1/6 - 1/(2 sigma^2)) is negative for every sigma < sqrt(3) rad, and eq 20 keeps sigma < pi/2: supercritical for every parameter set."}
  - {kind: finding, figure: fig5_sweep_sensors, metric: thresholds.lower, op: approx, value: 0.20, abs: 0.025, over: rate,
     max_rate: 0.5,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The near transition lies within 2.5 cm of the paper's 20 cm for at most half of the 15 layouts",
     note: "Measured 4 of 15 (n x cone/spacing: 6 x 1.5 at 0.207 m, 8 x 1.5 at 0.213, 10 x 1.5 at 0.191 (the default), 12 x 1.75 at 0.180); the family's near transitions range over 0.105-0.466 m, and 4 layouts have no near regime at all. The 20 cm is a property of the selected layout, not of NLAD."}

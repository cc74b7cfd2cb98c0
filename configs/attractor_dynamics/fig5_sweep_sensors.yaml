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
  - {kind: paper, figure: fig5_sweep_sensors, metric: pitchfork.supercritical, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "A pitch-fork (supercritical) bifurcation occurred",
     claim: "The far transition is a supercritical pitchfork over at least half of the 15 sensor layouts"}

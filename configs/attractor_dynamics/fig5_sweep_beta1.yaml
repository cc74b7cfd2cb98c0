# Fig 5 over the strength ratio beta1/lambda_t (eqs 19, 22; not given): e^2.75 ... e^3.75 (the fitted
# value e^3.25 puts the pitchfork at 65 cm; d* = beta2 ln(beta1/lambda_t) = 0.55 ... 0.75 m).
extends: _fig5_sweep.yaml
description: Fig-5 regimes and thresholds over beta1/lambda_t = e^2.75 ... e^3.75.
sweep:
  grid: {analysis.heading.nlad.beta1: [15.642631884188171, 20.085536923187668, 25.790339917193062,
                                                33.11545195869231, 42.52108200006278]}
figures:
  - type: threshold_sweep
    id: fig5_sweep_beta1
    parameter: analysis.heading.nlad.beta1
    caption: "Fig-5 robustness (not in the paper): the measured transition distances over the strength ratio beta1/lambda_t (e^2.75-e^3.75); grey bands: the paper's 65 and 20 cm +- 2.5 cm; hollow markers: not the paper's 1+1 / 2+2 / 1+1."
expect:
  - {kind: paper, figure: fig5_sweep_beta1, metric: regimes.paper_picture, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller. From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers. Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The three regimes 1+1 > 2+2 > 1+1 appear over at least half of the beta1/lambda_t range"}
  - {kind: check, figure: fig5_sweep_beta1, metric: pitchfork.supercritical, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "A pitch-fork (supercritical) bifurcation occurred",
     claim: "The far transition is a supercritical pitchfork over at least half of the beta1/lambda_t range",
     note: "Algebra (issue 21): at lambda = lambda_t the cubic coefficient lambda_t (1/6 - 1/(2 sigma^2)) is negative for every sigma < sqrt(3) rad, and eq 20 keeps sigma < pi/2: supercritical for every parameter set."}

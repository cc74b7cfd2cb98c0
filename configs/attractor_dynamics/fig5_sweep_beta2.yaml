# Fig 5 over the repulsion's decay length beta2 (eq 19; not given): 0.10 ... 0.30 m with beta1 and
# lambda_t fixed, so the pitchfork moves as d* = beta2 ln(beta1/lambda_t) = 3.25 beta2.
extends: _fig5_sweep.yaml
description: Fig-5 regimes and thresholds over beta2 = 0.10 ... 0.30 m.
sweep:
  grid: {analysis.heading.nlad.beta2: [0.1, 0.15, 0.2, 0.25, 0.3]}
figures:
  - type: threshold_sweep
    id: fig5_sweep_beta2
    parameter: analysis.heading.nlad.beta2
    caption: "Fig-5 robustness (not in the paper): the measured transition distances over the repulsion decay length beta2 (0.10-0.30 m, beta1 fixed); grey bands: the paper's 65 and 20 cm +- 2.5 cm; hollow markers: not the paper's 1+1 / 2+2 / 1+1."
expect:
  - {kind: paper, figure: fig5_sweep_beta2, metric: regimes.paper_picture, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller. From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers. Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The three regimes 1+1 > 2+2 > 1+1 appear over at least half of the beta2 range"}
  - {kind: check, figure: fig5_sweep_beta2, metric: pitchfork.supercritical, op: eq, value: true, over: rate, min_rate: 0.5,
     quote: "A pitch-fork (supercritical) bifurcation occurred",
     claim: "The far transition is a supercritical pitchfork over at least half of the beta2 range",
     note: "Algebra (issue 21): at lambda = lambda_t the cubic coefficient lambda_t (1/6 - 1/(2 sigma^2)) is negative for every sigma < sqrt(3) rad, and eq 20 keeps sigma < pi/2: supercritical for every parameter set."}
  - {kind: check, figure: fig5_sweep_beta2, metric: thresholds.upper, op: approx, value: 0.65, abs: 0.025, over: rate,
     min_rate: 0.2, max_rate: 0.2,
     claim: "The far transition is at 65 cm only at the fitted beta2 = 0.2 m (1 of 5)",
     note: "d* = 3.25 beta2 with beta1 fixed: 0.325 ... 0.975 m; the formula moves it by construction."}

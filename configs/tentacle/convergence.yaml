# Convergence of the discretised arm toward the paper's continuum: test 1 simulated with N = 4, 8, 16, 32
# segments. For each doubling the largest change over the motion of the tip position and of e(t) is
# measured (convergence.csv). The discretisation (piecewise-constant angles, midpoint target and midpoint
# quadrature of the PD density) is second order: each doubling should divide the change by ~4.
extends: _base.yaml
description: "Test 1 with N = 4, 8, 16, 32 segments: the motion converges as N grows"
analysis:
  type: tentacle_convergence
  segments: [4, 8, 16, 32]
  shape_term: shape
sim:
  t_final: 1.0   # the motion is over by then (|e| ~ 2e-4 of e(0)); the finest run (N = 32) costs most
expect:
  - {kind: check, metric: tip_change_ratio_max, op: le, value: 0.5,
     claim: "The tip trajectory converges as N grows: each doubling of N at least halves its change"}
  - {kind: check, metric: e_change_ratio_max, op: le, value: 0.5,
     claim: "e(t) converges as N grows: each doubling of N at least halves its change"}
  - {kind: check, metric: observed_order_tip_min, op: ge, value: 1.8,
     claim: "The discretisation is second order: log2 of the change ratio of the tip path >= 1.8 (2 expected)"}
  - {kind: check, metric: finest_tip_change, op: le, value: 1.0e-3,
     claim: "N = 16 -> 32 moves the tip by less than 1 mm over the whole motion"}
  # checks: the discretisation's numerics (the paper's continuum is its limit), not a paper statement
figures:
  - {type: tentacle_convergence, id: convergence,
     caption: "Not in the paper: the discretised arm converges to the continuum as N grows (second order)"}

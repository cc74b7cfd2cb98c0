# test2_eta.yaml's range continued a decade down: eta = 0.003, 0.01 (a ninetieth and a 27th of the
# Lyapunov guarantee 0.27), same four placements, N = 4. Eq 23's barrier is infinite only at the
# centreline (d -> 0); the arm's SURFACE (d = D/2) is kept clear only if eta is large enough, and here it
# is not at every placement: a finding, not a failure of the paper's statement at its (unknown) eta.
extends: test2_eta.yaml
description: "Test 2 over eta = 0.003, 0.01 (far below the Lyapunov guarantee) x 4 placements: the surface is not always clear"
sweep:
  grid:
    controller.terms[2].eta: [0.003, 0.01]
  zip:
    controller.terms[2].point[0]: [0.0636, 0.095, 0.1354, 0.0523]
    controller.terms[2].point[1]: [0.7935, 0.785, 0.7703, 0.5948]
    controller.terms[2].point[2]: [0.0539, 0.085, 0.1289, 0.0425]
  save_timeseries: false
figures:
  - {type: tentacle_sweep, id: fig4_eta_weak, caption: "Not in the paper: test 2 with eta far below the Lyapunov guarantee, 4 placements, N = 4"}
expect:
  - {kind: check, metric: term_peak_control.repulsion, op: gt, value: 0.0, over: all,
     claim: "Every point is threatened: the repulsion acted", note: "the guard, as test2_eta.yaml"}

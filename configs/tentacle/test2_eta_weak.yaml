# test2_eta.yaml's range continued down: eta = 0.0035 (a hundredth of the Lyapunov guarantee 0.27-0.32),
# same four placements, N = 4. Eq 23's barrier is infinite only at the
# centreline (d -> 0); the arm's SURFACE (d = D/2) is kept clear only if eta is large enough, and here it
# is not at every placement: a finding, not a failure of the paper's statement at its (unknown) eta.
extends: test2_eta.yaml
description: "Test 2 with eta = 0.0035 (a hundredth of the Lyapunov guarantee) x 4 placements: the surface is not always clear"
sweep:
  grid:
    controller.terms[2].eta: [0.0035]
  zip:
    controller.terms[2].point[0]: [0.0636, 0.095, 0.1354, 0.0523]
    controller.terms[2].point[1]: [0.7935, 0.785, 0.7703, 0.5948]
    controller.terms[2].point[2]: [0.0539, 0.085, 0.1289, 0.0425]
  save_timeseries: false
figures:
  - {type: tentacle_sweep, id: fig4_eta_weak, caption: "Not in the paper: test 2 with eta far below the Lyapunov guarantee, 4 placements, N = 4"}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - {kind: check, metric: term_peak_control.repulsion, op: gt, value: 0.0, over: all,
     claim: "Every point is threatened: the repulsion acted", note: "the guard, as test2_eta.yaml"}
  - {kind: finding, metric: arm.obstacle_min_distance, op: gt, value: 0.025, over: rate, max_rate: 0.25, figure: fig4,
     claim: "At eta = 0.0035 (a hundredth of the guaranteed eta) the arm's surface is NOT kept clear: at most 1 of 4 placements stays > D/2 = 25 mm",
     quote: "the repulsive potential acts like a potential barrier around the Γ -obstacle region that cannot be travesed by the robot's configuration",
     note: "Measured (N = 4, 4 placements on the free path): closest approaches 17.5, 19.6, 21.7 mm (tip placements) and 29.2 mm (mid-arm); the free arm passes ~5-8 mm from them. Eq 23's barrier is infinite only at the centreline (d -> 0); the surface needs eta of the order of the Lyapunov bound (0.27-0.32): at eta >= 0.035 (test2_eta.yaml) every placement is clear. The paper's eta is not given."}

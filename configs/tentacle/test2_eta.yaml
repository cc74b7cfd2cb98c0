# Test 2's clearance over eta (issue 22): the paper gives no eta, and test2.yaml's 0.02 was picked in a
# scan, so the barrier statement is checked here over a range fixed by physics, not by a scan:
#   the Lyapunov bound (pfnav/analysis/tentacle.py, `arm.eta_guarantee`): with exact compensation the
#   energy T + Pi_att + Pi_rep never grows, and a centreline within D/2 of the point costs at least
#   eta/2 B(D/2) of Pi_rep (B(d) = int_d^d0 (1/x - 1/d0)^2 dx = 4.9 /m at D/2 = 25 mm, d0 = 0.1 m), so
#   eta > Pi_att(0) / (B/2 - P0) GUARANTEES the surface's clearance: 0.265 for the tip placements, 0.314
#   for the mid-arm one (part of the arm starts within d0 of it: P0 > 0), N = 4 (0.27-0.32 at N = 32).
# The range is that bound's decade BELOW it, eta = 0.035, 0.1, 0.35 (the top just above the largest
# bound), where the clearance is not guaranteed (0.035 is a ninth of the bound) and so is tested;
# test2_eta_weak.yaml holds eta = 0.0035 (a hundredth), where it fails at some placements (a finding).
# Placements: test2_sweep.yaml's four points on the free path (each threatened: the free arm passes
# within ~8 mm of them), N = 4 (the paper's links; test2_sweep.yaml covers N = 4..32 at eta = 0.02, and
# the bound hardly depends on N: measured 0.265-0.319 over N = 4..32).
extends: test2.yaml
description: "Test 2 over eta = 0.035, 0.1, 0.35 (the decade below the Lyapunov guarantee) x 4 placements on the free path"
analysis:
  start_detail: 0   # no Fig 6c tables per point (no time series are kept)
sim:
  batch_size: 1   # one point per LSODA run (as test2_sweep.yaml)
  rtol: 1.0e-6    # as test2_sweep.yaml: changes the closest approach by 4e-9 m
  atol: 1.0e-8
sweep:
  grid:
    controller.terms[2].eta: [0.035, 0.1, 0.35]
  zip:
    controller.terms[2].point[0]: [0.0636, 0.095, 0.1354, 0.0523]
    controller.terms[2].point[1]: [0.7935, 0.785, 0.7703, 0.5948]
    controller.terms[2].point[2]: [0.0539, 0.085, 0.1289, 0.0425]
  save_timeseries: false
figures:
  - {type: tentacle_sweep, id: fig4_eta, caption: "Not in the paper: test 2 over eta (the decade below the Lyapunov guarantee) and 4 placements on the free path, N = 4"}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - {kind: check, metric: term_peak_control.repulsion, op: gt, value: 0.0, over: all,
     claim: "Every point of the eta sweep is threatened: the repulsion acted (peak repulsive force > 0)",
     note: "the guard of the clearance claim: a placement off the path would pass it trivially"}
  - {kind: check, metric: arm.eta_guarantee, op: le, value: 0.35, over: all,
     claim: "Construction: the range's top eta = 0.35 is above the Lyapunov guarantee at every placement",
     note: "the range is the decade below the bound (pfnav/analysis/tentacle.py)"}
  - {kind: paper, metric: arm.obstacle_min_distance, op: gt, value: 0.025, over: rate, min_rate: 1.0, figure: fig4,
     claim: "Test 2 over eta in [0.035, 0.35] (down to a ninth of the guaranteed eta) x 4 placements: every point of the arm stays clear of the obstacle (> D/2 = 25 mm)",
     quote: "the repulsive potential acts like a potential barrier around the Γ -obstacle region that cannot be travesed by the robot's configuration"}
  - {kind: paper, metric: arm.final_max_joint_to_target, op: le, value: 1.0e-4, over: rate, min_rate: 1.0, figure: fig4,
     claim: "Test 2 over eta in [0.035, 0.35] x 4 placements: the arm ends on the target shape, every joint within 0.1 mm of Gamma_T",
     quote: "Fig. 4. Motion of the arm towards target position."}

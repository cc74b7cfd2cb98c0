# Test 1 with a MODEL MISMATCH (issue 22): the arm is 10 % heavier (rho = 0.077 kg/m) than the gravity
# compensation's model (rho = 0.07, eq 12), as a real arm's mass is known only so well. The paper's
# control (eqs 16-17, 29-31) has no integral action, so the arm settles where the PD's pull balances the
# uncompensated tenth of gravity: k1 h (q_k - q_T,k) + 0.1 rho g h (l - s_k) cos q_k = 0 (theta_k on
# target), 3.8e-3 rad for the first segment. The check below compares the settled shape with that
# static equilibrium, solved in the analysis from eq 12 (pfnav/analysis/tentacle.py): it sees the
# plant's gravity lever and mass distribution (point masses, a reversed gravity), the compensation's
# model and the PD's stiffness together. Not a paper statement (the paper assumes the exact model).
extends: test1.yaml
description: "Test 1 on an arm 10 % heavier than the compensation's model: the settled shape is the static equilibrium"
plant:
  density: 0.077
controller:
  terms:
    - {type: tentacle_gravity_compensation, name: gravity, density: 0.07}
    - {type: tentacle_shape_pd, name: shape, k1: 12.5, k2: 1.58, target: linear, value: 0.7853981633974483}
analysis:
  start_detail: 0
figures: []
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # 1e-3 of the offset: the slow mode leaves ~1e-7 of e(0) = 0.5 rad m after 2 s, i.e. < 1e-4 of the
  # 3.8e-3 rad offset; the integrator's tolerances (rtol 1e-8) are far below it.
  - {kind: check, metric: arm.static_offset_vs_equilibrium, op: le, value: 1.0e-3,
     claim: "A 10 % mass error: the arm settles on the static equilibrium of the uncompensated tenth of gravity (within 1e-3 of its 3.8e-3 rad offset)",
     note: "physics: eqs 12, 29-31 at rest; sees the plant's gravity and mass distribution against eq 12"}
  - {kind: check, metric: arm.final_max_angle_error, op: ge, value: 1.0e-3,
     claim: "The mismatch is seen: the arm ends >= 1e-3 rad off p_T (test 1's target claims would fail; predicted 3.8e-3 rad)",
     note: "the scene's construction: the paper's law has no integral action, so its convergence to p_T needs the exact gravity model it assumes (eqs 16-17)"}

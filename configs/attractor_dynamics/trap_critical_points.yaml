# Section 2.2 (eqs 4-13) in the trap scene (_trap_scene.yaml: two discs, the target behind the gap): the
# critical points of Khatib's U for the disc robot (d from its rim, R = 0.2 m, as the heading-robot PFM
# terms and the grown obstacles of trap_point_mass.yaml) and the eq-11 eigenvalues of the damped point
# mass at each. Gains as Figs 3-4 (xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m), kd = 1 /s.
# Measured: 4 critical points: the target (sink), a minimum of U at (-0.463, 0) in front of the gap
# (Hessian eigenvalues 5.43 and 24.9 /s^2, a sink of eq 10 with Re mu = -0.5 /s), two saddles at
# (-0.483, +-0.401) beside it (the passes around the pair).
extends: _trap_scene.yaml
description: Critical points of Khatib's potential in the two-disc trap scene; the spurious minimum's Hessian.
analysis:
  type: khatib_critical_points
  xi: 1.0
  eta: 0.02
  d0: 0.5
  kd: 1.0
  goal: [1.2, 0.0]
  robot_radius: 0.2
  box: [[-1.5, 1.5], [-1.5, 1.5]]
  n_grid: 121
expect:
  - {kind: check, metric: n_spurious_sinks, op: eq, value: 1,
     claim: "The trap scene has one minimum of U other than the target (a sink of eq 10)",
     note: "The scene was built to have it (the paper's footnote 2 says it 'may' occur); this documents that it does."}
  - {kind: check, metric: spurious_minimum.hessian_min_eigenvalue, op: gt, value: 0.0,
     claim: "The spurious critical point is a true minimum: both Hessian eigenvalues > 0 (5.43, 24.9 /s^2)",
     note: "A minimum, unlike the Fig-2 scene's saddle (khatib_critical_points.yaml); eqs 12-13 with kd > 0 then give Re mu < 0."}
  - {kind: check, metric: spurious_minimum.max_real_mu, op: lt, value: 0.0,
     claim: "(i) with kd > 0 the spurious minimum is a sink of eq 10 (all Re mu < 0)",
     note: "Eqs 12-13: s^2 + kd s + h = 0 for each Hessian eigenvalue h > 0 has Re s < 0 (algebra, hence a check)."}
  - {kind: check, metric: max_hessian_deviation_from_closed_form, op: le, value: 1.0e-4,
     claim: "The finite-difference Hessians agree with the closed-form disc Hessian (relative 1e-4)",
     note: "Hess U_r = U_r'' n n^T + U_r' (I - n n^T)/|x - c| per disc (khatib_critical_points.disc_hessian); central differences of step 1e-4 m carry an O(step^2) error (4e-6 measured)."}
  - {kind: check, metric: max_closed_form_deviation, op: le, value: 1.0e-9, claim: "Eqs 12-13 give the eigenvalues of eq 11",
     note: "Algebra of the paper's closed form against numpy's eigenvalues."}

# Section 2.2 (eqs 9-13): critical points of the Khatib potential in the Fig-2 plane and the eigenvalues
# of the damped point mass at each. Obstacle: the disc of the time simulations (r = 0.1 m at the origin).
# Goal at (0.7, 0): 0.6 m behind the surface, just outside d0 = 0.5 m, so that U is smooth at the goal
# (at 0.5 m the goal sits on the d0 kink of eq 4 and the finite-difference Hessian straddles it).
paper: attractor_dynamics
description: Khatib potential critical points, eq 11 Jacobian eigenvalues vs the eq 12-13 closed form.
obstacles:
  - name: pole
    shape: {type: circle, center: [0.0, 0.0], radius: 0.1}
analysis:
  type: khatib_critical_points
  xi: 1.0                    # /s^2, as Figs 3-4
  eta: 0.02                  # m^3/s^2
  d0: 0.5                    # m
  kd: 1.0                    # /s, as the eq-27 speed law of the comparison runs
  goal: [0.7, 0.0]
  box: [[-1.5, 1.5], [-1.5, 1.5]]
  n_grid: 121
expect:
  - {kind: paper, metric: n_sinks, op: eq, value: 1,
     quote: "k_d > 0, Re(mu_i) < 0, i = 1, ..., 4, then X_0 is a sink of (10);",
     claim: "(i) the minimum of U (the goal) is a sink for kd > 0"}
  - {kind: check, metric: n_saddles, op: eq, value: 1,
     claim: "The extra critical point of U (in front of the obstacle) is a saddle of eq 10, not a sink",
     note: "The paper's footnote allows 'a minimum other than the target's position'; with a disc obstacle the sum gives a saddle of U (a minimum on the symmetry line only), hence a saddle of eq 10 by eqs 12-13. This is why perturbed PFM runs pass the obstacle (fig2_pfm_*)."}
  - {kind: check, metric: sinks_are_minima, op: eq, value: true, claim: "Sinks are minima of U",
     note: "Eqs 12-13 with kd > 0: a sink iff the Hessian is positive definite; checks the Hessian classification."}
  - {kind: check, metric: max_closed_form_deviation, op: le, value: 1.0e-9, claim: "Eqs 12-13 give the eigenvalues of eq 11",
     note: "Algebra of the paper's closed form against numpy's eigenvalues."}
  - {kind: check, metric: quadratic_well_deviation, op: le, value: 1.0e-12,
     claim: "Single quadratic well: mu = (-kd +- sqrt(kd^2 - 4 xi))/2, each double",
     note: "Analytic case without obstacle."}
  - {kind: check, metric: goal_sink_error, op: le, value: 1.0e-6, claim: "The sink is at the goal",
     note: "U has its minimum at the goal when the goal is outside d0 of the obstacle (construction)."}

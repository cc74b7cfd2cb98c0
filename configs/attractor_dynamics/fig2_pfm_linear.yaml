# Fig-2 comparison, PFM with the linear heading law eq 14, 20 perturbed runs (see _fig2_comparison.yaml).
# F = F_a + F_r (eqs 6-7) at the robot centre, d measured from the rim of the same R = 0.2 m robot.
extends: _fig2_comparison.yaml
description: PFM heading law eq 14 + eq-27 speed (v >= 0) + stochastic force, 20 perturbed starts.
controller:
  terms:
    # Khatib gains of the Fig 3-4 analyses: xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m; k = 1 /s.
    - {type: pfm_heading, name: heading, law: linear, k: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    # Speed, eq 27, kept v >= 0 (eq 26 holds "for v > 0").
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2, min_speed: 0.0,
       brake_time: 0.005}
expect:
  - {kind: finding, figure: fig2_comparison, metric: final_goal_error, op: ge, value: 1.0, over: rate, max_rate: 0.0,
     quote: "However, the summation of the contributions from target and obstacles, may result in a minimum other than the target's position.",
     claim: "Fig-2 scene: PFM eq 14 trapped in front of the obstacle (>= 1 m from the target at 60 s) in none of the 20 perturbed runs",
     note: "The critical point of U in front of the pole is a saddle (khatib_critical_points), and eq 14's jump at psi_F + pi turns the robot to one side as F reverses: with the stochastic force and +-2 cm / +-2 deg start perturbations PFM eq 14 goes around the pole and reaches the target in 20/20 runs (at 9.4-9.9 s, 4x faster than NLAD), never trapped."}
  - {kind: paper, figure: fig2_comparison, metric: min_clearance, op: gt, value: 0.25, over: rate, min_rate: 1.0,
     quote: "U_r(x) should tend to infinity as the robot approaches the obstacles' surface.",
     claim: "Fig-2 scene: the PFM eq-14 robot keeps its rim more than 5 cm from the obstacle (centre clearance > R + 0.05 m) in every run",
     note: "Strict (issue 21): R = 0.2 m plus a stated 5 cm margin, not contact (>= R passed at contact). Measured 0.2665-0.2667 m (centre)."}
  - {kind: check, figure: fig2_comparison, metric: reached, op: eq, value: true, over: rate, min_rate: 1.0,
     claim: "PFM eq 14 reaches the target in every perturbed run",
     note: "Not a statement of the paper; the recorded outcome of the fair comparison (see the finding above)."}
  - {kind: check, figure: fig2_comparison, metric: state_min.v, op: ge, value: -1.0e-6, over: all,
     claim: "The PFM speed stays >= 0 (eq 26 needs v > 0)",
     note: "Guaranteed by the min_speed projection of pfm_speed; shown to document the choice."}

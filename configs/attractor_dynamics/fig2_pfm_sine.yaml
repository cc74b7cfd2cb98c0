# Fig-2 comparison, PFM with the sine heading law eq 15, 20 perturbed runs (see _fig2_comparison.yaml).
# F = F_a + F_r (eqs 6-7) at the robot centre, d measured from the rim of the same R = 0.2 m robot.
extends: _fig2_comparison.yaml
description: PFM heading law eq 15 + eq-27 speed (v >= 0) + stochastic force, 20 perturbed starts.
controller:
  terms:
    # Khatib gains of the Fig 3-4 analyses: xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m (the repulsion acts
    # within 0.5 m of the obstacle surface); k = 1 (s/m, multiplied by |F|).
    - {type: pfm_heading, name: heading, law: sine, k: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    # Speed, eq 27 (the polar form of eq 9): v' = |F| cos(phi - psi_F) - kd v, kd = 1 /s, kept v >= 0
    # (eq 26 holds "for v > 0"; without it the robot backs away from the obstacle when F reverses).
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2, min_speed: 0.0,
       brake_time: 0.005}
expect:
  - {kind: finding, figure: fig2_comparison, metric: final_goal_error, op: ge, value: 1.0, over: rate, max_rate: 0.0,
     quote: "However, the summation of the contributions from target and obstacles, may result in a minimum other than the target's position.",
     claim: "Fig-2 scene: PFM eq 15 trapped in front of the obstacle (>= 1 m from the target at 60 s) in none of the 20 perturbed runs",
     note: "The critical point of U in front of the pole is a saddle, not a minimum (khatib_critical_points: 1 sink, 1 saddle): PFM eq 15 stops there only from the exact symmetric start without noise and with eq 27 as printed, backing away at v < 0 (fig2_pfm_sine_symmetric.yaml: x = -0.485 m). With the stochastic force and +-2 cm / +-2 deg start perturbations it is trapped in 0/20 runs."}
  - {kind: check, figure: fig2_comparison, metric: state_min.v, op: ge, value: -1.0e-6, over: all,
     claim: "The PFM speed stays >= 0 (eq 26 needs v > 0)",
     note: "Guaranteed by the min_speed projection of pfm_speed; shown to document the choice."}
  - {kind: paper, figure: fig2_comparison, metric: min_clearance, op: gt, value: 0.25, over: rate, min_rate: 1.0,
     quote: "U_r(x) should tend to infinity as the robot approaches the obstacles' surface.",
     claim: "Fig-2 scene: the PFM eq-15 robot keeps its rim more than 5 cm from the obstacle (centre clearance > R + 0.05 m) in every run",
     note: "Strict (issue 21): R = 0.2 m plus a stated 5 cm margin, not contact (>= R passed at contact). Measured 0.2666-0.2673 m (centre)."}
  - {kind: check, figure: fig2_comparison, metric: final_goal_error, op: le, value: 0.15, over: rate, min_rate: 1.0,
     claim: "PFM eq 15 passes the obstacle and ends within 15 cm of the target in every run (reached within 5 cm: 0/20)",
     note: "Not a statement of the paper; recorded outcome. Near the target |F| -> 0, so eq 15's turning rate k|F| vanishes and the stochastic force keeps the robot circling 9-10 cm from the target."}

# Theorems 1 and 2 of harmonic_smc checked numerically for the dipole of eq 18 with the scene's R = 1 m,
# h = 2, Rbar = 20 m (obstacle frozen; obstacle at the origin, goal at (D, 0)). Cases:
# - Case 1, R~ constant: R~ = R with D = 6 m (obstacle 1's distance from the goal) and D = 2 m; R~ = Rbar
#   = 20 m with D = 30 m (the proof's other constant radius; it assumes R~ < D).
# - Case 2, R~(r) = min(Rbar, R + h/(r beta)) with the E2 term of eq 26, beta = 0.3, 0.6, 1 (beta is
#   |V_theta| / |V|: small = heading at each other), D = 6 m.
# Theorem 1 is checked on a polar grid (240 radii from 1 mm to Rbar x 72 angles) at every point inside
# its own security circle where the hypothesis R~ < D holds; points inside a circle with R~ >= D (the
# paper: "the assumption R < D can be relaxed in practical applications"; a sub-area then points toward
# the obstacle) are counted in metrics.json (theorem1.<case>.outside_hypothesis), not claimed.
# Theorem 2: gradient lines dp/ds = E/|E| (solve_ivp RK45, max step 0.25 m) from a 10 x 10 grid of starts
# in [-15, 15]^2 ([-30, 40] x [-35, 35] for the Rbar case) outside the security circle; a line "ends at the goal" when it comes within 5 cm of it
# (a terminal event) within 200 m of arc length.
# The field is the scenario's harmonic_smc term's own (extends _scene.yaml for it: its R, Rbar, h, the E2
# flag, beta's guard and any `ablate:` of the term), so the Theorem checks follow the controller. Beside the
# theorems, two direct checks of the term's field:
# - gradient: E against a central-difference gradient (step 1 um) of eq 18 written from the paper, with
#   R~(r) = R + h/(r beta) (beta fixed), on a polar grid where R~ is not saturated: E2 (eq 26) is the part
#   of -grad U through R~(r). Tolerance 1e-5 relative: the difference's round-off (~1e-16 |U| / (1e-6 |grad
#   U|) < 1e-9) and truncation ((1e-6 / 0.05)^2 ~ 4e-10) are far below it;
# - far_side_zero: the zero of E_r on the axis behind the obstacle. With rho1 = R~/(R~ + D), eq 22 there is
#   E_r = rho1/r - 1/(r + D), zero exactly at r = rho1 D/(1 - rho1) = R~: Theorem 1's circle is the
#   largest invariant one (Case 1; 1e-6: the bisection's precision). With E2 > 0 (Case 2) the zero lies
#   outside R~(r).
extends: _scene.yaml
name: harmonic_smc/theorems
paper: harmonic_smc
description: "Theorems 1-2: flow away from the obstacle inside the security circle; gradient lines end at the goal."
analysis:
  type: dipole_theorems
  R: 1.0
  R_max: 20.0
  h: 2.0
  cases:
    - {name: static_D6, D: 6.0}
    - {name: static_D2, D: 2.0}
    - {name: rbar_D30, D: 30.0, radius: 20.0, starts_box: [-30.0, 40.0, -35.0, 35.0]}
    - {name: cone_beta03, D: 6.0, beta: 0.3}
    - {name: cone_beta06, D: 6.0, beta: 0.6}
    - {name: cone_beta1, D: 6.0, beta: 1.0}
  n_radii: 60
  n_angles: 72
  starts_box: [-15.0, 15.0, -15.0, 15.0]
  n_starts: 10
  goal_radius: 0.05
  max_length: 200.0
figures:
  - type: dipole_gradient_lines
    id: theorems
    caption: "Not a paper figure: Theorems 1 and 2 for the eq-18 dipole. Gradient lines from a grid of starts end at the goal; inside the security circle the flow points away from the obstacle."
expect:
  - {kind: paper, quote: "THEOREM 1: Inside the security circle of radius R the gradient lines of (18) are directed away from the obstacle center.",
     metric: theorem1.static_D6.fraction_positive, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 1 (static_D6): inside the security circle (R~ < D) the flow -grad U points away from the obstacle"}
  - {kind: paper, quote: "THEOREM 2: All the gradient lines of (18) terminate in the goal point.",
     metric: theorem2.static_D6.fraction_reached, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 2 (static_D6): every gradient line from the grid of starts ends at the goal"}
  - {kind: paper, quote: "THEOREM 1: Inside the security circle of radius R the gradient lines of (18) are directed away from the obstacle center.",
     metric: theorem1.static_D2.fraction_positive, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 1 (static_D2): inside the security circle (R~ < D) the flow -grad U points away from the obstacle"}
  - {kind: paper, quote: "THEOREM 2: All the gradient lines of (18) terminate in the goal point.",
     metric: theorem2.static_D2.fraction_reached, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 2 (static_D2): every gradient line from the grid of starts ends at the goal"}
  - {kind: paper, quote: "THEOREM 1: Inside the security circle of radius R the gradient lines of (18) are directed away from the obstacle center.",
     metric: theorem1.rbar_D30.fraction_positive, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 1 (rbar_D30): inside the security circle (R~ < D) the flow -grad U points away from the obstacle"}
  - {kind: paper, quote: "THEOREM 2: All the gradient lines of (18) terminate in the goal point.",
     metric: theorem2.rbar_D30.fraction_reached, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 2 (rbar_D30): every gradient line from the grid of starts ends at the goal"}
  - {kind: paper, quote: "THEOREM 1: Inside the security circle of radius R the gradient lines of (18) are directed away from the obstacle center.",
     metric: theorem1.cone_beta03.fraction_positive, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 1 (cone_beta03): inside the security circle (R~ < D) the flow -grad U points away from the obstacle"}
  - {kind: paper, quote: "THEOREM 2: All the gradient lines of (18) terminate in the goal point.",
     metric: theorem2.cone_beta03.fraction_reached, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 2 (cone_beta03): every gradient line from the grid of starts ends at the goal"}
  - {kind: paper, quote: "THEOREM 1: Inside the security circle of radius R the gradient lines of (18) are directed away from the obstacle center.",
     metric: theorem1.cone_beta06.fraction_positive, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 1 (cone_beta06): inside the security circle (R~ < D) the flow -grad U points away from the obstacle"}
  - {kind: paper, quote: "THEOREM 2: All the gradient lines of (18) terminate in the goal point.",
     metric: theorem2.cone_beta06.fraction_reached, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 2 (cone_beta06): every gradient line from the grid of starts ends at the goal"}
  - {kind: paper, quote: "THEOREM 1: Inside the security circle of radius R the gradient lines of (18) are directed away from the obstacle center.",
     metric: theorem1.cone_beta1.fraction_positive, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 1 (cone_beta1): inside the security circle (R~ < D) the flow -grad U points away from the obstacle"}
  - {kind: paper, quote: "THEOREM 2: All the gradient lines of (18) terminate in the goal point.",
     metric: theorem2.cone_beta1.fraction_reached, op: eq, value: 1.0, figure: theorems,
     claim: "Theorem 2 (cone_beta1): every gradient line from the grid of starts ends at the goal"}
  - {kind: check, note: "The grid of starts is large enough to test Theorem 2 in the Rbar case.",
     metric: theorem2.rbar_D30.starts, op: ge, value: 50, figure: theorems,
     claim: "(the Rbar case has >= 50 starts outside its 20 m circle)"}
  - {kind: check, metric: gradient.cone_beta03.max_relative_error, op: le, value: 1.0e-5, figure: theorems,
     note: "E of the term against -grad U of eq 18 by central differences (E2 of eq 26 is its part through R~(r)).",
     claim: "the term's E (E1 + E2) is -grad U of eq 18 with R~(r) = R + h/(r beta), beta = 0.3 (max relative error <= 1e-5)"}
  - {kind: check, metric: gradient.cone_beta06.max_relative_error, op: le, value: 1.0e-5, figure: theorems,
     note: "As above, beta = 0.6.",
     claim: "the term's E is -grad U of eq 18 through R~(r), beta = 0.6"}
  - {kind: check, metric: gradient.cone_beta1.max_relative_error, op: le, value: 1.0e-5, figure: theorems,
     note: "As above, beta = 1.",
     claim: "the term's E is -grad U of eq 18 through R~(r), beta = 1"}
  - {kind: check, metric: far_side_zero.static_D6.ratio, op: approx, value: 1.0, rel: 1.0e-6, figure: theorems,
     note: "rho1 = R/(R + D) puts the zero of E_r behind the obstacle exactly on the security circle (eq 22).",
     claim: "rho1 = R/(R + D): E_r = 0 behind the obstacle exactly at r = R (D = 6 m)"}
  - {kind: check, metric: far_side_zero.static_D2.ratio, op: approx, value: 1.0, rel: 1.0e-6, figure: theorems,
     note: "As above, D = 2 m.",
     claim: "rho1 = R/(R + D): E_r = 0 behind the obstacle exactly at r = R (D = 2 m)"}
  - {kind: check, metric: far_side_zero.rbar_D30.ratio, op: approx, value: 1.0, rel: 1.0e-6, figure: theorems,
     note: "As above with R~ = Rbar (beta = 0, head-on): rho1 must follow R~ (R~/(R~ + D)).",
     claim: "rho1 = R~/(R~ + D) at R~ = Rbar = 20 m: E_r = 0 behind the obstacle exactly at r = Rbar"}
  - {kind: check, metric: far_side_zero.cone_beta03.ratio, op: ge, value: 1.0, figure: theorems,
     note: "E2 > 0 inside R~(r) (the proof of Theorem 1, Case 2) moves the zero outward.",
     claim: "Case 2 (beta = 0.3): E_r = 0 behind the obstacle only outside R~(r)"}

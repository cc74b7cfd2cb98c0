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

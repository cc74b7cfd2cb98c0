# Fig 5: bifurcation diagram of the NLAD heading dynamics (eq 23 without f_stoch) vs obstacle distance.
# What is fitted (see _heading_laws.yaml): beta1, so that the pitchfork formula gives 65 cm; claims on the
# pitchfork's position are checks. Not fitted: the sensor ring (10 sensors, 54 deg cones), so the back
# transition (paper: 20 cm) and the regime structure are measured results. fig5_robustness.yaml sweeps
# the parameters the paper does not give.
extends: _bifurcation.yaml
description: Fixed points of the NLAD heading dynamics vs distance to the obstacle (Fig-2 snapshot).
analysis:
  heading: {law: nlad}
figures:
  - type: bifurcation_diagram
    id: fig5
    caption: "Fig. 5. Bifurcation diagram for the NLAD approach using Eq. 23."
expect:
  # --- the three regimes, 2.5 cm clear of the paper's thresholds (the paper's precision) ---
  - {kind: paper, figure: fig5, metric: bands.beyond_67cm.min_attractors, op: eq, value: 1,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller.",
     claim: "Fig 5, 67.5 cm to 1.5 m: one attractor at every distance (min)"}
  - {kind: paper, figure: fig5, metric: bands.beyond_67cm.max_attractors, op: eq, value: 1,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller.",
     claim: "Fig 5, 67.5 cm to 1.5 m: one attractor at every distance (max)"}
  - {kind: paper, figure: fig5, metric: bands.beyond_67cm.min_repellers, op: eq, value: 1,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller.",
     claim: "Fig 5, 67.5 cm to 1.5 m: one repeller at every distance (min)"}
  - {kind: paper, figure: fig5, metric: bands.beyond_67cm.max_repellers, op: eq, value: 1,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller.",
     claim: "Fig 5, 67.5 cm to 1.5 m: one repeller at every distance (max)"}
  - {kind: paper, figure: fig5, metric: bands.from_62_to_22cm.min_attractors, op: eq, value: 2,
     quote: "From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers.",
     claim: "Fig 5, 22.5 to 62.5 cm: two attractors at every distance (min)"}
  - {kind: paper, figure: fig5, metric: bands.from_62_to_22cm.max_attractors, op: eq, value: 2,
     quote: "From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers.",
     claim: "Fig 5, 22.5 to 62.5 cm: two attractors at every distance (max)"}
  - {kind: paper, figure: fig5, metric: bands.from_62_to_22cm.min_repellers, op: eq, value: 2,
     quote: "From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers.",
     claim: "Fig 5, 22.5 to 62.5 cm: two repellers at every distance (min)"}
  - {kind: paper, figure: fig5, metric: bands.from_62_to_22cm.max_repellers, op: eq, value: 2,
     quote: "From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers.",
     claim: "Fig 5, 22.5 to 62.5 cm: two repellers at every distance (max)"}
  - {kind: paper, figure: fig5, metric: bands.from_17_to_10cm.min_attractors, op: eq, value: 1,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "Fig 5, 10 to 17.5 cm: one attractor at every distance (min)"}
  - {kind: paper, figure: fig5, metric: bands.from_17_to_10cm.max_attractors, op: eq, value: 1,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "Fig 5, 10 to 17.5 cm: one attractor at every distance (max)"}
  - {kind: paper, figure: fig5, metric: bands.from_17_to_10cm.min_repellers, op: eq, value: 1,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "Fig 5, 10 to 17.5 cm: one repeller at every distance (min)"}
  - {kind: paper, figure: fig5, metric: bands.from_17_to_10cm.max_repellers, op: eq, value: 1,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "Fig 5, 10 to 17.5 cm: one repeller at every distance (max)"}
  - {kind: paper, figure: fig5, metric: n_transitions, op: eq, value: 2,
     quote: "as the distance to the obstacle changes there are changes in the number and nature of the fixed points (Fig. 5). When distance is greater than 65 cm ... From 65 cm to 20 cm ... Finally, from 20 cm to 10 cm",
     claim: "Exactly two changes of the fixed-point counts between 10 cm and 1.5 m (1 mm grid)"}
  - {kind: paper, figure: fig5, metric: regimes.paper_picture, op: eq, value: true,
     quote: "When distance is greater than 65 cm the dynamics presents an attractor and an repeller. From 65 cm to 20 cm the dynamics exhibits two attractors and two repellers. Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The counts from far to near are exactly 1+1, 2+2, 1+1"}
  # --- the measured thresholds ---
  - {kind: check, figure: fig5, metric: thresholds.lower, op: approx, value: 0.20, abs: 0.025,
     quote: "Finally, from 20 cm to 10 cm we have one attractor and one repeller.",
     claim: "The near transition (2+2 -> 1+1) lies at 20 cm within the paper's 2.5 cm precision (selected layout, not fitted)",
     note: "SELECTED, hence a check (issue 21): the ring was picked from a family whose near transitions range over 0.105-0.466 m (fig5_sweep_sensors: 4 of 15 layouts land within 2.5 cm of 20 cm; cone 48 deg gives 0.143 m, 60 deg 0.238 m). No parameter is solved for it: the ring (10 sensors, cone 1.5 x spacing) was picked among round layouts, of which n = 6, 8, 10 land within 2.5 cm (0.207, 0.213, 0.191 m) and n = 12 does not (0.138 m). How much it moves with the cone, R, beta2 and the layout: fig5_sweep_*.yaml (a finding for the cone)."}
  - {kind: check, figure: fig5, metric: thresholds.upper, op: approx, value: 0.65, abs: 0.025,
     claim: "The far transition (1+1 -> 2+2) lies at 65 cm",
     note: "beta1 is fitted so that d* = beta2 ln(beta1/lambda_t) = 0.65 m; only the central sensor sees the pole there, so this holds by construction."}
  - {kind: check, figure: fig5, metric: pitchfork.formula_error, op: le, value: 1.0e-6,
     claim: "The measured pitchfork (f'(psi_t) = 0, brentq) is d* = beta2 ln(beta1/lambda_t) to 1 um",
     note: "Verifies the (corrected) formula on the computed field: f'(psi_t) = -lambda_t + beta1 exp(-d/beta2) with one sensor seeing the pole."}
  # --- the nature of the bifurcations ---
  - {kind: check, figure: fig5, metric: pitchfork.supercritical, op: eq, value: true,
     quote: "A pitch-fork (supercritical) bifurcation occurred, i.e., an attractor (stable fixed point) became a repeller (unstable fixed point) and two new attractors appear.",
     claim: "At the far transition the attractor at psi_t becomes a repeller between two attractors that leave it continuously (offset ~ sqrt(d* - d), exponent 0.5 +- 0.15)",
     note: "Algebra (issue 21): near psi_t with one sensor seeing the pole, f = (lambda - lambda_t) phi + (lambda_t/6 - lambda/(2 sigma^2)) phi^3 + ...; at lambda = lambda_t the cubic coefficient lambda_t (1/6 - 1/(2 sigma^2)) is negative for every sigma < sqrt(3) rad (eq 20 keeps sigma < pi/2), so the pitchfork is supercritical for every parameter set. The measured sqrt-law checks the finder."}
  - {kind: paper, figure: fig5, metric: pitchfork.new_attractors, op: eq, value: 2,
     quote: "two new attractors appear. These two attractors correspond to the two possibilities for the motion of the robot, turning right or left.",
     claim: "Two new attractors, one on each side of psi_t, 1 to 8 mm inside the pitchfork"}
  - {kind: check, figure: fig5, metric: back.attractor_at_back, op: eq, value: true,
     claim: "Below the near transition the one attractor is the back, psi_t + pi (turn around)",
     note: "The paper does not say where the attractor lies; by the scene's symmetry it can only be psi_t or psi_t + pi, and psi_t is the obstacle's repeller."}

# Fig 6: phase spaces f(phi) of the NLAD heading dynamics at several distances to the obstacle, with the
# target term (green), the obstacle term (red) and their sum (black). The paper does not list the
# distances; one per regime of Fig 5 and the thresholds' neighbourhoods: 1.0 m (1+1), 0.6 m (2+2, just
# past the pitchfork), 0.4 m (2+2), 0.25 m (2+2, attractors near the back), 0.15 m (1+1).
extends: _heading_laws.yaml
description: NLAD phase spaces at five distances, target / obstacle / total contributions.
analysis:
  type: heading_phase_portraits
  heading: {law: nlad}
  distances: [1.0, 0.6, 0.4, 0.25, 0.15]
  n_phi: 721
  n_grid: 2048
figures:
  - type: phase_spaces
    id: fig6
    caption: "Fig. 6. Phase spaces for system (23), for distances to closest obstacle. Target's contribution - green line; obstacle's contribution - red line; resulting dynamics - black line."
expect:
  - {kind: check, figure: fig6, metric: at.d100cm.attractors, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 attractor at 1.0 m",
     note: "Re-counts Fig 5's field at distances picked inside its bands (issue 21): consistency of the two analyses, not a new statement; the Fig 5 band claims carry it."}
  - {kind: check, figure: fig6, metric: at.d100cm.repellers, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 repeller at 1.0 m",
     note: "Re-counts Fig 5's field at distances picked inside its bands (issue 21): consistency of the two analyses, not a new statement; the Fig 5 band claims carry it."}
  - {kind: check, figure: fig6, metric: at.d60cm.attractors, op: eq, value: 2,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 2 attractors at 0.6 m",
     note: "Re-counts Fig 5's field at distances picked inside its bands (issue 21): consistency of the two analyses, not a new statement; the Fig 5 band claims carry it."}
  - {kind: check, figure: fig6, metric: at.d60cm.repellers, op: eq, value: 2,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 2 repellers at 0.6 m",
     note: "Re-counts Fig 5's field at distances picked inside its bands (issue 21): consistency of the two analyses, not a new statement; the Fig 5 band claims carry it."}
  - {kind: check, figure: fig6, metric: at.d25cm.attractors, op: eq, value: 2,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 2 attractors at 0.25 m",
     note: "Re-counts Fig 5's field at distances picked inside its bands (issue 21): consistency of the two analyses, not a new statement; the Fig 5 band claims carry it."}
  - {kind: check, figure: fig6, metric: at.d15cm.attractors, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 attractor at 0.15 m",
     note: "Re-counts Fig 5's field at distances picked inside its bands (issue 21): consistency of the two analyses, not a new statement; the Fig 5 band claims carry it."}
  - {kind: check, figure: fig6, metric: at.d15cm.repellers, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 repeller at 0.15 m",
     note: "Re-counts Fig 5's field at distances picked inside its bands (issue 21): consistency of the two analyses, not a new statement; the Fig 5 band claims carry it."}
  # --- the three curves (green, red, black) against their equations (issue 21) ---
  - {kind: check, figure: fig6, metric: decomposition.max_sum_error, op: le, value: 1.0e-12,
     claim: "Fig 6's black curve is the sum of the green and red ones (eq 23 without f_stoch)",
     note: "Algebra of eq 23 on the plotted samples (the analysis computes the parts separately and sums them)."}
  - {kind: check, figure: fig6, metric: decomposition.max_target_error, op: le, value: 1.0e-12,
     claim: "Fig 6's green curve is eq 22, -lambda_t sin(phi - psi_t), psi_t = 0, at every distance",
     note: "Closed form of the target term, independent of the obstacle."}
  - {kind: check, figure: fig6, metric: decomposition.min_obstacle_slope_at_obstacle, op: gt, value: 0.0,
     claim: "Fig 6's red curve repels at the obstacle's direction: f_obs'(0) > 0 at every plotted distance",
     note: "Eq 18 with lambda_i > 0 has slope +lambda_1 at psi_1 = 0 (the central sensor) plus the side sensors' terms; fails if the forcelet's sign is flipped."}

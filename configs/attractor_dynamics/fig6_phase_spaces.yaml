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
  - {kind: paper, figure: fig6, metric: at.d100cm.attractors, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 attractor at 1.0 m"}
  - {kind: paper, figure: fig6, metric: at.d100cm.repellers, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 repeller at 1.0 m"}
  - {kind: paper, figure: fig6, metric: at.d60cm.attractors, op: eq, value: 2,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 2 attractors at 0.6 m"}
  - {kind: paper, figure: fig6, metric: at.d60cm.repellers, op: eq, value: 2,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 2 repellers at 0.6 m"}
  - {kind: paper, figure: fig6, metric: at.d25cm.attractors, op: eq, value: 2,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 2 attractors at 0.25 m"}
  - {kind: paper, figure: fig6, metric: at.d15cm.attractors, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 attractor at 0.15 m"}
  - {kind: paper, figure: fig6, metric: at.d15cm.repellers, op: eq, value: 1,
     quote: "In Fig. 6 phase spaces for different distances to the obstacle are presented, which confirm the existence and nature of the fixed points.",
     claim: "Fig 6 confirms Fig 5: 1 repeller at 0.15 m"}

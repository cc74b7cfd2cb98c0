# Fig 4: bifurcation diagram of the PFM sine heading law (eq 31, i.e. eq 15 scaled by |F|).
extends: _bifurcation.yaml
description: Fixed points of phi' = -k |F| sin(phi - psi_F) vs distance to the obstacle.
analysis:
  heading: {law: pfm_sine}
figures:
  - type: bifurcation_diagram
    id: fig4
    caption: "Fig. 4. Bifurcation diagram for PFM using the nonlinear system (31)."
expect:
  - {metric: bands.everywhere.min_attractors, op: eq, value: 1, figure: fig4,
     claim: "Fig 4: one attractor at every distance (minimum count)"}
  - {metric: bands.everywhere.max_attractors, op: eq, value: 1, figure: fig4,
     claim: "Fig 4: one attractor at every distance (maximum count)"}
  - {metric: bands.everywhere.min_repellers, op: eq, value: 1, figure: fig4,
     claim: "Fig 4: one repeller at every distance (minimum count)"}
  - {metric: bands.everywhere.max_repellers, op: eq, value: 1, figure: fig4,
     claim: "Fig 4: one repeller at every distance (maximum count)"}

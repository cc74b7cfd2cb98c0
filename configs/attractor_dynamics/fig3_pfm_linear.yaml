# Fig 3: bifurcation diagram of the PFM linear heading law (eq 30 = eq 14) in the Fig-2 scenario.
extends: _bifurcation.yaml
description: Fixed points of phi' = -k wrap(phi - psi_F) vs distance to the obstacle.
analysis:
  heading: {law: pfm_linear}
figures:
  - type: bifurcation_diagram
    id: fig3
    caption: "Fig. 3. Bifurcation diagram for PFM using the linear system (30)."
expect:
  - {metric: bands.everywhere.min_attractors, op: eq, value: 1, figure: fig3,
     claim: "Fig 3: the linear law has exactly one attractor at every distance (minimum count)"}
  - {metric: bands.everywhere.max_attractors, op: eq, value: 1, figure: fig3,
     claim: "Fig 3: the linear law has exactly one attractor at every distance (maximum count)"}
  - {metric: max_attractor_offset_from_psi_f, op: le, value: 1.0e-9, figure: fig3,
     claim: "Eq 30: the attractor is psi_F, the direction of the total force"}

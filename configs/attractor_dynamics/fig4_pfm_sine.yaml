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
  - {kind: check, figure: fig4, metric: bands.everywhere.min_attractors, op: eq, value: 1,
     quote: "For the case of the nonlinear system (31), we have two fixed points - an attractor and a repeller.",
     claim: "Fig 4: one attractor at every distance (minimum count)",
     note: "Algebra (issue 21): -k |F| sin(phi - psi_F) with F != 0 has exactly an attractor psi_F and a repeller psi_F + pi at every distance."}
  - {kind: check, figure: fig4, metric: bands.everywhere.max_attractors, op: eq, value: 1,
     quote: "For the case of the nonlinear system (31), we have two fixed points - an attractor and a repeller.",
     claim: "Fig 4: one attractor at every distance (maximum count)",
     note: "Algebra (issue 21): -k |F| sin(phi - psi_F) with F != 0 has exactly an attractor psi_F and a repeller psi_F + pi at every distance."}
  - {kind: check, figure: fig4, metric: bands.everywhere.min_repellers, op: eq, value: 1,
     quote: "For the case of the nonlinear system (31), we have two fixed points - an attractor and a repeller.",
     claim: "Fig 4: one repeller at every distance (minimum count)",
     note: "Algebra (issue 21): -k |F| sin(phi - psi_F) with F != 0 has exactly an attractor psi_F and a repeller psi_F + pi at every distance."}
  - {kind: check, figure: fig4, metric: bands.everywhere.max_repellers, op: eq, value: 1,
     quote: "For the case of the nonlinear system (31), we have two fixed points - an attractor and a repeller.",
     claim: "Fig 4: one repeller at every distance (maximum count)",
     note: "Algebra (issue 21): -k |F| sin(phi - psi_F) with F != 0 has exactly an attractor psi_F and a repeller psi_F + pi at every distance."}
  - {kind: check, figure: fig4, metric: n_transitions, op: eq, value: 0,
     quote: "We can observe that the number of fixed points doesn't change if we change the distance to the obstacle.",
     claim: "Fig 4: the counts never change between 0.1 and 1.5 m",
     note: "Algebra (issue 21): -k |F| sin(phi - psi_F) with F != 0 has exactly an attractor psi_F and a repeller psi_F + pi at every distance."}
  - {kind: paper, figure: fig4, metric: attractor_deg_at_nearest, op: approx, value: 180.0, abs: 1.0e-6,
     quote: "U_r(x) should tend to infinity as the robot approaches the obstacles' surface.",
     claim: "Fig 4: at 10 cm the repulsion dominates, the attractor psi_F points away from the obstacle (pi)"}
  - {kind: check, figure: fig4, metric: attractor_deg_at_farthest, op: approx, value: 0.0, abs: 1.0e-6,
     quote: "F_a is the attractive force that guides the robot to the target.",
     claim: "Fig 4: at 1.5 m (beyond d0) the attractor psi_F points to the target (0)",
     note: "By construction (issue 21): beyond d0 eq 6 gives F_r = 0, so psi_F is the target's direction 0."}

# Fig 3: bifurcation diagram of the PFM linear heading law (eq 30 = eq 14) in the Fig-2 scenario.
# On the circle eq 30 jumps at psi_F + pi (a sign change - to +, not a zero): drawn as a dashed line,
# not as a fixed point; the paper draws eq 30 on the line, where it has no jump.
extends: _bifurcation.yaml
description: Fixed points of phi' = -k wrap(phi - psi_F) vs distance to the obstacle.
analysis:
  heading: {law: pfm_linear}
figures:
  - type: bifurcation_diagram
    id: fig3
    caption: "Fig. 3. Bifurcation diagram for PFM using the linear system (30)."
expect:
  - {kind: check, figure: fig3, metric: bands.everywhere.min_attractors, op: eq, value: 1,
     quote: "We can observe that the number of fixed points doesn't change if we change the distance to the obstacle.",
     claim: "Fig 3: the linear law has exactly one attractor at every distance 0.1-1.5 m (minimum count)",
     note: "Algebra (issue 21): eq 30 has exactly one zero, psi_F, whatever F is, at every distance; the count cannot change."}
  - {kind: check, figure: fig3, metric: bands.everywhere.max_attractors, op: eq, value: 1,
     quote: "we can see that it has only one fixed point, psi_F, which is asymptotically stable - an attractor",
     claim: "Fig 3: the linear law has exactly one attractor at every distance 0.1-1.5 m (maximum count)",
     note: "Algebra (issue 21): eq 30 has exactly one zero, psi_F, whatever F is, at every distance; the count cannot change."}
  - {kind: check, figure: fig3, metric: zeros_per_distance.min, op: eq, value: 1,
     quote: "we can see that it has only one fixed point",
     claim: "Fig 3: exactly one zero of f at every distance (fewest)",
     note: "Algebra (issue 21): eq 30 has exactly one zero, psi_F, whatever F is, at every distance; the count cannot change."}
  - {kind: check, figure: fig3, metric: zeros_per_distance.max, op: eq, value: 1,
     quote: "we can see that it has only one fixed point",
     claim: "Fig 3: exactly one zero of f at every distance (most)",
     note: "Algebra (issue 21): eq 30 has exactly one zero, psi_F, whatever F is, at every distance; the count cannot change."}
  - {kind: check, figure: fig3, metric: max_attractor_offset_from_psi_f, op: le, value: 1.0e-9,
     claim: "Eq 30: the attractor is psi_F, the direction of the total force",
     note: "Eq 30 vanishes only at psi_F by construction; checks the finder and the force direction."}
  - {kind: check, figure: fig3, metric: jumps_per_distance.min, op: eq, value: 1,
     claim: "On the circle eq 30 jumps once per distance, at psi_F + pi (not a fixed point)",
     note: "The wrap of phi - psi_F to (-pi, pi] puts a sign change there by construction; the paper, on the line, has none."}
  - {kind: paper, figure: fig3, metric: attractor_deg_at_nearest, op: approx, value: 180.0, abs: 1.0e-6,
     quote: "U_r(x) should tend to infinity as the robot approaches the obstacles' surface.",
     claim: "Fig 3: at 10 cm the repulsion dominates, the attractor psi_F points away from the obstacle (pi)"}
  - {kind: check, figure: fig3, metric: attractor_deg_at_farthest, op: approx, value: 0.0, abs: 1.0e-6,
     quote: "F_a is the attractive force that guides the robot to the target.",
     claim: "Fig 3: at 1.5 m (beyond d0) the attractor psi_F points to the target (0)",
     note: "By construction (issue 21): beyond d0 eq 6 gives F_r = 0, so psi_F is the target's direction 0."}

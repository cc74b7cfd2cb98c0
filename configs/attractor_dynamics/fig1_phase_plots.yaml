# Fig 1: phase plots of the PFM heading laws eq 30 (linear, top) and eq 31 (sine, bottom) around psi_F.
# psi_F is arbitrary (the plots are drawn relative to it); 0 rad; k = 1 /s (any k > 0 scales the axis).
paper: attractor_dynamics
description: Phase plots of eq 30 and eq 31 over one turn centred on psi_F.
analysis: {type: pfm_phase_plots, psi_f: 0.0, k: 1.0, n_phi: 721, n_grid: 2048}
figures:
  - type: pfm_phase_plots
    id: fig1
    caption: "Fig. 1. Phase plot for the system Eq. 30 (top) and for the system Eq. 31 (bottom), where psi_F is the direction of the total force, F."
expect:
  - {kind: check, figure: fig1, metric: eq30.attractors, op: eq, value: 1,
     quote: "we can see that it has only one fixed point, psi_F, which is asymptotically stable - an attractor, since Dh = -k < 0 (Fig. 1 - top)",
     claim: "Eq 30 has only one fixed point, psi_F, an attractor",
     note: "Algebra (issue 21): -k wrap(phi - psi_F) vanishes only at psi_F with slope -k; -k sin(phi - psi_F) at psi_F (slope -k) and psi_F + pi (+k), for every k > 0 and psi_F. Reproduces the paper's derivation, not a behaviour."}
  - {kind: check, figure: fig1, metric: eq30.jumps, op: eq, value: 1,
     claim: "On the circle eq 30 jumps at psi_F + pi (a jump repeller, not a zero; the paper draws the line)",
     note: "A consequence of wrapping phi - psi_F to (-pi, pi], where the paper is silent."}
  - {kind: check, figure: fig1, metric: eq31.attractors, op: eq, value: 1,
     quote: "So, psi_F is asymptotically stable - an attractor, and psi_F + pi is unstable - a repeller (Fig. 1 - bottom).",
     claim: "Eq 31: psi_F is an attractor",
     note: "Algebra (issue 21): -k wrap(phi - psi_F) vanishes only at psi_F with slope -k; -k sin(phi - psi_F) at psi_F (slope -k) and psi_F + pi (+k), for every k > 0 and psi_F. Reproduces the paper's derivation, not a behaviour."}
  - {kind: check, figure: fig1, metric: eq31.repellers, op: eq, value: 1,
     quote: "So, psi_F is asymptotically stable - an attractor, and psi_F + pi is unstable - a repeller (Fig. 1 - bottom).",
     claim: "Eq 31: psi_F + pi is a repeller",
     note: "Algebra (issue 21): -k wrap(phi - psi_F) vanishes only at psi_F with slope -k; -k sin(phi - psi_F) at psi_F (slope -k) and psi_F + pi (+k), for every k > 0 and psi_F. Reproduces the paper's derivation, not a behaviour."}

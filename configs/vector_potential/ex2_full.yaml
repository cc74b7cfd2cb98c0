# Fig 8: PPC + LAC + clamp + damping along the normal. "The LAC yanked the arm from the local equilibrium
# zone and drove it around the obstacle so that u_g was able to sweep it to the target."
#
# The reading of eqs 4-9 (the same in every ex2_* file; the reasons are given here only):
# band: width 0.3 m (delta), grid 0.02 m, C = 1. Only eq 6 (V1n, Q_n, V2n = V1n / C) is solved on the grid
#   (Shortley-Weller, second order, pfnav/fields/harmonic.py); it does not depend on the target.
# u_g: {kp, space} in the band is the steering's model of the goal PD (eq 3: "u_1 is dependent on u_g and
#   the geometry of the corresponding obstacle"); tests/papers check it equals the goal term's kp.
# Gamma_T / Gamma_o, xi_r, xi_n, the clamp's extent: derived per target (pfnav/control/partition.py): with
#   the robot at rest on the band, u_g either pulls it away on a path clear of the rectangle (Gamma_T) or
#   slides it along the face; Gamma_o is where that sliding ends at a rest point (Fig 7's local minimum).
#   xi_r: the Gamma_T point nearest the target. The way round: the side on which u_g's potential has the
#   lower barrier between the rest point and Gamma_T; xi_n: the end of Gamma_o on the other side. For the
#   shipped target: Gamma_o = the top face and the upper left face, round the left end, xi_r = (1.5, 0.65)
#   on the bottom face; targets right of x ~ 3.5 go round the right end.
# LAC (eqs 5, 8, 9): Q_t = Q_n turned by 90 deg toward xi_r (eq 8's field, see pfnav/fields/boundary.py),
#   magnitude alpha_2(q) V2t, alpha_2 = gain + dominate * (u_g's pull back along the face): eq 5's
#   alpha_2(q) is a function of q and eq 11 sizes a PPC gain from the opposing dynamics in the same way.
#   gain 1.5 N on top of the cancelled pull; `plateau` profile: V2t = 1 between Gamma and Gamma' (eq 9's
#   data) with a ramp to zero AT Gamma' over the outer 20 % of [C/2, C] ("an LAC is added between Gamma and
#   Gamma' with a strength that is set to zero at Gamma'"). The linear `inner` profile (1 on Gamma, 0 on
#   Gamma') stalled at targets x ~ 2.9-3.5: the clamp holds a gripper that u_g pulls outward at V1n ~ 0.65,
#   where `inner` gives 30 % strength, exactly what cancels u_g's pull (13 of 60 sweep targets not reached).
# PPC (eqs 4, 6, 7): alpha_1 = a0 + a1 |q'_n|, a0 = 1 N (the PD's push into the top face is 0.1-0.5 N for
#   targets behind the rectangle), a1 = 2.5 N s/m (Example 1's speed term (k/dx)|x'|, brakes the landing).
# clamp (eq 7, V2n = -1 on Gamma'_o): the exact profile for a clamp all round (affine in V1n on each side
#   of Gamma') weighted by Gamma_o (ramped over 5 cm of arc); a0 = the PPC's a0.
# damping (section V's u_d): b V2n (q'^T Q_n) Q_n, b = 2 N s/m (about the PD's kd = 3).
# These gains are the ones of the earlier, hand-placed reading (the values then were found by documented
# sweeps); with the derived partition none was retuned.
extends: _ex2_base.yaml
description: PPC + LAC + clamp + normal damping; the gripper goes round the rectangle to the target.
# motion.* metrics (pfnav/analysis/motion_metrics.py): the path's shakiness over the motion only, for Fig 9.
analysis: {type: motion_metrics, min_speed: 0.01}
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
    - type: harmonic_ppc
      name: ppc
      band: &band {width: 0.3, spacing: 0.02, C: 1.0, u_g: {kp: 0.5, space: joint}}
      a0: 1.0
      a1: 2.5
    - {type: harmonic_lac, name: lac, band: *band, gain: 1.5, dominate: 1.0, profile: plateau}
    - {type: harmonic_clamp, name: clamp, band: *band, a0: 1.0}
    - {type: normal_damping, name: damping, band: *band, gain: 2.0}
figures:
  - type: workspace_path
    id: fig8
    caption: "Figure-8 PPC+LAC+Clamp+Damping controls"
    extent: [-0.5, 6.8, -0.6, 2.6]   # the paper's view of the workspace (the rectangle and the start)
    clearance: true      # distance to the rectangle vs time, with Gamma_delta and Gamma' (bounces, "pushed out")
    highlight_term: lac  # the samples where the LAC acts (u_lac != 0), from the time series
    torques: true
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    metric: collided
    op: eq
    value: false
    claim: "Fig 8: no penetration of the rectangle"
    quote: "It smoothly deflects the motion away from the obstacles in a manner that prevents collision"
    figure: fig8
  # The 2 cm margin is not the paper's (it says "prevents collision", claimed above), and over the 60 targets
  # of ex2_targets_sweep it holds at 26/60 only: the verdict follows the rate (issue 19 item 2), a finding.
  - kind: finding
    metric: min_clearance
    op: ge
    value: 0.02
    claim: "Fig 8: >= 2 cm clearance at the shipped target (4.4 cm), but at only 26/60 targets (ex2_targets_sweep)"
    quote: "the LAC yanked the arm from the local equilibrium zone and drove it around the obstacle"
    note: "A margin chosen for 'prevents collision' (the paper gives none). Measured 4.4 cm here; over 60
      seeded targets 26/60 keep >= 2 cm over every integration step (smallest 3 mm, none touches): see ex2_targets_sweep.yaml."
    figure: fig8
  - kind: paper
    metric: term_active_time.lac
    op: ge
    value: 1.0
    claim: "Fig 8: the LAC acts (for more than a second) to drive the arm round"
    quote: "the LAC yanked the arm from the local equilibrium zone and drove it around the obstacle"
    figure: fig8
  - kind: paper
    metric: final_goal_error
    op: le
    value: 0.01
    claim: "Fig 8: u_g sweeps the gripper to the target (final error <= 1 cm)"
    quote: "drove it around the obstacle so that u_g was able to sweep it to the target"
    figure: fig8

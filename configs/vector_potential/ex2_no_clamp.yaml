# Fig 10: PPC + LAC only (no clamp, no damping): "the field from u_g pushed the arm outside the region of
# efficacy of the LAC therefore trapping the robot in a local minima." Band and gains as in ex2_full.yaml.
# The LAC (`inner` profile) acts between Gamma and Gamma' = {V1n = C/2} only; on the top face Gamma' lies
# 0.150 m from the face (V1n solved for this band, checked at x = 1.0, 1.285, 1.85 and 3.0; the figure draws
# Gamma' dotted and the samples where the LAC acts in orange). What happens: the gripper lands on the top
# face near x = 1.95; the landing carries it inside Gamma' (closest approach 0.135 m from the face) and the
# LAC acts for ~0.6 s (peak 0.23, |(tau, F)|), pushing it left along the face (the path differs from Fig
# 7's by at most 3 cm). The PPC then bounces it back out and u_g holds it out: at rest the PPC balances
# u_g's push into the face, a0 V2n = push, and that push on the top face (~0.34 N) is less than
# a0 / 2 = 0.5 N, so the rest point has V2n < 1/2, i.e. lies beyond Gamma' (0.198 m from the face), where
# the LAC's strength is 0. Without the clamp nothing pulls the gripper back inside Gamma' (in Figs 8 and 9
# the clamp does), so it stays at the PD + PPC local equilibrium near x = 1.43 on the top face: the same
# local minimum as Fig 7's (the brief LAC action does not move the end point).
# How the target and gains were found, and the region where this happens: ex2_full.yaml.
extends: _ex2_base.yaml
description: PPC + LAC without the clamp; the LAC acts during the landing, then the gripper is pushed out
  of its region and trapped on the top face.
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
    - type: harmonic_ppc
      name: ppc
      band: &band {width: 0.3, spacing: 0.02, C: 1.0, xi_r: [1.5, 0.8], xi_n: [3.0, 1.2],
                   clamp_ends: [[0.6, 0.8], [6.0, 0.8]]}
      a0: 1.0
      a1: 2.5
    - {type: harmonic_lac, name: lac, band: *band, gain: 1.5, profile: inner}
figures:
  - type: workspace_path
    id: fig10
    caption: "Figure-10 PPC+LAC controls only"
    highlight_term: lac  # the samples where the LAC acts (u_lac != 0), from the time series
expect:
  - metric: collided
    op: eq
    value: false
    claim: "Fig 10: no penetration"
    figure: fig10
  # term_peak_control.lac: the peak norm of the LAC's joint-space control (tau, F). 0.1 is well above the
  # solver's noise (exactly 0 when the gripper stays beyond Gamma'); measured 0.231.
  - metric: term_peak_control.lac
    op: gt
    value: 0.1
    claim: "Fig 10: the landing takes the gripper inside Gamma' and the LAC acts (peak |u_lac| > 0.1)"
    figure: fig10
  - metric: min_clearance
    op: lt
    value: 0.15
    claim: "Fig 10: ... i.e. closer to the face than Gamma' (0.150 m from the top face)"
    figure: fig10
  - metric: final_clearance
    op: ge
    value: 0.15
    claim: "Fig 10: the arm is pushed back out of the LAC's region: it ends beyond Gamma'"
    figure: fig10
  - metric: final_goal_error
    op: ge
    value: 0.5
    claim: "Fig 10: trapped in a local minimum short of the target"
    figure: fig10
  - metric: final_state.r_dot
    op: approx
    value: 0.0
    abs: 1.0e-3
    claim: "Fig 10: ... at rest there (radial speed ~ 0 at the end)"
    figure: fig10
  - metric: final_state.theta_dot
    op: approx
    value: 0.0
    abs: 1.0e-3
    claim: "Fig 10: ... at rest there (angular speed ~ 0 at the end)"
    figure: fig10

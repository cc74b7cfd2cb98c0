# Fig 10: PPC + LAC only (no clamp, no damping): "the field from u_g pushed the arm outside the region of
# efficacy of the LAC therefore trapping the robot in a local minima." Band and gains as in ex2_full.yaml.
# The LAC (`inner` profile) acts between Gamma and Gamma' only; without the clamp nothing pulls the gripper
# back inside Gamma', and at rest the PPC holds it where a0 V2n = the PD's push (V2n < 1/2: outside Gamma').
# Finding: with these gains the gripper never gets inside Gamma' at all (it lands slowly; its closest
# approach is 0.17 m from the face), so the LAC never acts and the path is the one of Fig 7. The paper's
# Fig 10 suggests the LAC moved the arm a little before it was pushed out; ours is "kept out".
extends: _ex2_base.yaml
description: PPC + LAC without the clamp; trapped outside the LAC's region on the top face.
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
    - type: harmonic_ppc
      name: ppc
      band: &band {width: 0.3, spacing: 0.02, C: 1.0, xi_r: [1.5, 0.8], xi_n: [3.0, 1.2],
                   clamp_ends: [[0.6, 0.8], [6.0, 0.8]]}
      a0: 1.0
      a1: 2.0
    - {type: harmonic_lac, name: lac, band: *band, gain: 1.5, profile: inner}
figures:
  - type: workspace_path
    id: fig10
    caption: "Figure-10 PPC+LAC controls only"
expect:
  - metric: collided
    op: eq
    value: false
    claim: "Fig 10: no penetration"
    figure: fig10
  - metric: final_clearance
    op: ge
    value: 0.15
    claim: "Fig 10: u_g pushes the gripper out of the LAC's region (beyond Gamma', mid-band, 0.15 m)"
    figure: fig10
  - metric: final_goal_error
    op: ge
    value: 0.5
    claim: "Fig 10: trapped in a local minimum short of the target"
    figure: fig10
  - metric: term_peak_control.lac
    op: approx
    value: 0.0
    abs: 1.0e-9
    claim: "(finding) the gripper never enters the LAC's region Gamma..Gamma', so the LAC never acts"
    figure: fig10

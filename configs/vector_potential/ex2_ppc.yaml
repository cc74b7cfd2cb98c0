# Fig 7: the rectangle with a PPC around it (no LAC, clamp or damping): "the radial force field successfully
# prevented the gripper from colliding with the obstacle. However, motion bounced back and forth on the
# surface till it finally settled short of reaching its target." Band and gains as in ex2_full.yaml.
extends: _ex2_base.yaml
description: PPC only; no penetration, settles on the top face short of the target.
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
    - type: harmonic_ppc
      name: ppc
      band: {width: 0.3, spacing: 0.02, C: 1.0, xi_r: [1.5, 0.8], xi_n: [3.0, 1.2],
             clamp_ends: [[0.6, 0.8], [6.0, 0.8]]}
      a0: 1.0
      a1: 2.5
figures:
  - type: workspace_path
    id: fig7
    caption: "Figure-7 Obstacle added (PPC only)."
expect:
  - metric: collided
    op: eq
    value: false
    claim: "Fig 7: the PPC prevents the gripper from colliding with the obstacle"
    figure: fig7
  - metric: final_goal_error
    op: ge
    value: 0.5
    claim: "Fig 7: the motion settles short of the target"
    figure: fig7
  - metric: final_state.r_dot
    op: approx
    value: 0.0
    abs: 1.0e-3
    claim: "Fig 7: ... and has settled (radial speed ~ 0 at the end)"
    figure: fig7
  - metric: final_state.theta_dot
    op: approx
    value: 0.0
    abs: 1.0e-3
    claim: "Fig 7: ... and has settled (angular speed ~ 0 at the end)"
    figure: fig7

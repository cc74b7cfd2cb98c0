# Fig 7: the rectangle with a PPC around it (no LAC, clamp or damping): "the radial force field successfully
# prevented the gripper from colliding with the obstacle. However, motion bounced back and forth on the
# surface till it finally settled short of reaching its target." Reading and gains as in ex2_full.yaml.
extends: _ex2_base.yaml
description: PPC only; no penetration, bounces, settles on the top face short of the target.
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
    - type: harmonic_ppc
      name: ppc
      band: {width: 0.3, spacing: 0.02, C: 1.0, u_g: {kp: 0.5, space: joint}}
      a0: 1.0
      a1: 2.5
figures:
  - type: workspace_path
    id: fig7
    caption: "Figure-7 Obstacle added (PPC only)."
    extent: [-0.5, 6.8, -0.6, 2.6]   # the paper's view of the workspace (the rectangle and the start)
    clearance: true      # distance to the rectangle vs time, with Gamma_delta and Gamma' (bounces, "pushed out")
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    metric: collided
    op: eq
    value: false
    claim: "Fig 7: the PPC prevents the gripper from colliding with the obstacle"
    quote: "As can be seen the radial force field successfully prevented the gripper from colliding with the obstacle."
    figure: fig7
  # obstacle_bounces: sign changes of d/dt of the distance to the rectangle (the normal velocity), rates
  # below 1 mm/s not counted (pfnav/analysis/metrics.py). "Back and forth" = at least two.
  - kind: paper
    metric: obstacle_bounces.rect
    op: ge
    value: 2
    claim: "Fig 7: the motion bounces on the surface (>= 2 sign changes of the normal velocity)"
    quote: "However, motion bounced back and forth on the surface till it finally settled short of reaching its target."
    figure: fig7
  - kind: paper
    metric: final_goal_error
    op: ge
    value: 0.5
    claim: "Fig 7: the motion settles short of the target (>= 0.5 m from it)"
    quote: "However, motion bounced back and forth on the surface till it finally settled short of reaching its target."
    figure: fig7
  - kind: paper
    metric: final_state.r_dot
    op: approx
    value: 0.0
    abs: 1.0e-3
    claim: "Fig 7: ... and has settled (radial speed ~ 0 at the end)"
    quote: "till it finally settled short of reaching its target"
    figure: fig7
  - kind: paper
    metric: final_state.theta_dot
    op: approx
    value: 0.0
    abs: 1.0e-3
    claim: "Fig 7: ... and has settled (angular speed ~ 0 at the end)"
    quote: "till it finally settled short of reaching its target"
    figure: fig7
  # Where Fig 7's rest point sits relative to the band (issue 19 item 3: a claim that sees delta). At rest
  # the PPC's a0 V2n balances u_g's push p into the top face (0.34 N here), so V2n = p / a0 < 1/2: beyond
  # Gamma' (0.15 m on a face of the 0.3 m band, V1n about linear in the distance there) and inside Gamma_delta
  # (V2n > 0). A consequence of the chosen a0 and delta, not a statement of the paper: a check.
  - kind: check
    metric: final_clearance
    op: ge
    value: 0.15
    claim: "Fig 7: the rest point lies beyond Gamma' (>= delta / 2 = 0.15 m from the face: p < a0 / 2)"
    note: "Measured 0.198 m (V2n = p / a0 = 0.34, so about (1 - 0.34) delta)."
    figure: fig7
  - kind: check
    metric: final_clearance
    op: le
    value: 0.3
    claim: "Fig 7: the rest point lies inside the band (<= delta = 0.3 m from the face, where the PPC acts)"
    note: "Measured 0.198 m. With the band twice as wide (the band_doubled ablation) it moves to ~0.4 m."
    figure: fig7

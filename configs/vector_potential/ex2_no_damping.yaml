# Fig 9: PPC + LAC + clamp, without the damping along the normal: "This results in a shaky path."
# Reading and gains as in ex2_full.yaml (reasons there).
extends: _ex2_base.yaml
description: PPC + LAC + clamp without normal damping; a shakier path.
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
figures:
  - type: workspace_path
    id: fig9
    caption: "Figure-9 PPC+LAC+Clamp Controls"
    extent: [-0.5, 6.8, -0.6, 2.6]   # the paper's view of the workspace (the rectangle and the start)
    clearance: true      # distance to the rectangle vs time, with Gamma_delta and Gamma' (bounces, "pushed out")
    highlight_term: lac  # the samples where the LAC acts (u_lac != 0), from the time series
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # Fig 9's verdict includes the 60-target rates (issue 19 item 4): the paper states only "a shaky path" for
  # Fig 9; no penetration and reaching hold at the shipped target but at 34/60 and 47/60 of the targets of
  # ex2_targets_no_damping, so they are findings here (the verdict follows the rate).
  - kind: finding
    metric: collided
    op: eq
    value: false
    claim: "Fig 9: no penetration at the shipped target, but 26/60 targets go through (ex2_targets_no_damping)"
    quote: "It smoothly deflects the motion away from the obstacles in a manner that prevents collision"
    note: "Measured: min clearance 1.7 cm here; over 60 seeded targets 34/60 keep out (see ex2_targets_no_damping)."
    figure: fig9
  - kind: finding
    metric: final_goal_error
    op: le
    value: 0.01
    claim: "Fig 9: reaches the shipped target, but only 47/60 of the targets (ex2_targets_no_damping)"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
    note: "Measured: within 1 cm here; 47/60 over 60 seeded targets (10 still bounce at 100 s, 3 went through)."
    figure: fig9
  # "Shaky" relative to Fig 8 (ex2_full, read from the same output root; `pfnav check` re-checks cross-run
  # claims after all runs), "visibly": >= 25 % more. motion.jitter (pfnav/analysis/motion_metrics.py) is the
  # RMS normal acceleration over the samples where the gripper moves (>= 1 cm/s): unlike path_jitter it does
  # not change with the horizon once the arm rests (Fig 8: 0.207 m/s^2 at t_final 40 s and 100 s alike).
  - kind: paper
    metric: motion.jitter
    op: gt
    value_from: {run: vector_potential/ex2_full, factor: 1.25}
    claim: "Fig 9: without the normal damping the path is visibly shakier than Fig 8's (motion jitter > 1.25x)"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
    note: "Measured 0.301 vs 0.207 m/s^2 (1.45x) over 27.9 s and 28.9 s of motion."
    figure: fig9
  - kind: finding
    metric: heading_variation
    op: lt
    value_from: {run: vector_potential/ex2_full, factor: 2.0}
    claim: "Fig 9: 'visibly shakier' read as >= 2x Fig 8's heading variation is NOT reached"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
    note: "Measured at the shipped target: heading variation 12.9 rad vs Fig 8's 12.2 rad (1.05x). The metric
      cannot see the damping: Fig 8's is 12.2, 12.1, 12.1, 11.5 rad for normal damping b = 2, 3.65, 6, 10.
      It is the route's total turning, and 7.7 rad of Fig 8's come from one 3 cm loop at the top-left
      corner (t = 5-10 s, 4-9 cm/s: the arm overshoots beyond Gamma', where the LAC is zero, and turns back).
      What the figure shows (Fig 9's landing bounce on the top face) is motion along the normal, and every
      measure of it is ~1.5x Fig 8's, not 2x: path jitter 1.42x, RMS normal speed in the band 1.49x, the
      clearance's back-and-forth (total variation minus one descent and one rise) 1.72x. Why: the joint
      PD's kd = 3 damps the normal motion as well (on the top face ~1.7 N s/m: 3 sin^2(theta) +
      (3 / r^2) cos^2(theta) at r ~ 2), and the normal damping b V2n is at most 2 (about 1 where the clamp
      holds the arm), so removing it removes less than half the normal damping. Only b ~ 10 (not given by
      the paper, not shipped) gives a 2.2x RMS normal speed."
    figure: fig9

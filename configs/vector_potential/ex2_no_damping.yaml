# Fig 9: PPC + LAC + clamp, without the damping along the normal: "This results in a shaky path."
# Reading and gains as in ex2_full.yaml (reasons there).
extends: _ex2_base.yaml
description: PPC + LAC + clamp without normal damping; a shakier path.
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
    clearance: true      # distance to the rectangle vs time, with Gamma_delta and Gamma' (bounces, "pushed out")
    highlight_term: lac  # the samples where the LAC acts (u_lac != 0), from the time series
expect:
  - kind: paper
    metric: collided
    op: eq
    value: false
    claim: "Fig 9: no penetration without the damping either"
    quote: "It smoothly deflects the motion away from the obstacles in a manner that prevents collision"
    figure: fig9
  - kind: paper
    metric: final_goal_error
    op: le
    value: 0.01
    claim: "Fig 9: still reaches the target (the damping is removed, not the LAC or the clamp)"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
    figure: fig9
  # path_jitter: RMS of the path's normal acceleration; heading_variation: total turning of the path [rad]
  # (pfnav/analysis/metrics.py). Both read ex2_full's results from the same output root (`pfnav check`
  # re-checks cross-run claims after all runs). "Shaky" relative to Fig 8, "visibly": >= 25 % more jitter.
  - kind: paper
    metric: path_jitter
    op: gt
    value_from: {run: vector_potential/ex2_full, factor: 1.25}
    claim: "Fig 9: without the normal damping the path is visibly shakier than Fig 8's (jitter > 1.25x)"
    quote: "In Figure-9 the damping along the normal is removed. This results in a shaky path."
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

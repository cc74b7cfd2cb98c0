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
    note: "Measured at the shipped target: heading variation 12.9 rad vs Fig 8's 12.2 rad (1.05x), path
      jitter 0.159 vs 0.112 (1.42x), clearance 1.7 cm vs 4.4 cm. Without the damping the landing bounces
      higher into the band (visible in the figure), but the clamp + LAC, which cancel u_g's pull along the
      face, make Fig 8's own path turn about as much. This claim pins '< 2x' so a change that reaches 2x
      shows up."
    figure: fig9

# Fig 9: PPC + LAC + clamp, without the damping along the normal: "This results in a shaky path."
# Band and gains as in ex2_full.yaml (reasons there).
extends: _ex2_base.yaml
description: PPC + LAC + clamp without normal damping; a shakier path.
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
    - {type: harmonic_clamp, name: clamp, band: *band, a0: 1.0}
figures:
  - type: workspace_path
    id: fig9
    caption: "Figure-9 PPC+LAC+Clamp Controls"
    highlight_term: lac  # the samples where the LAC acts (u_lac != 0), from the time series
expect:
  - metric: collided
    op: eq
    value: false
    claim: "Fig 9: no penetration without the damping either"
    figure: fig9
  # path_jitter: RMS of the path's normal acceleration (pfnav/analysis/metrics.py). "Visibly shakier" is
  # stated as at least 25 % more than Fig 8's, read from ex2_full's results (run it first; `pfnav check`
  # runs the configs in name order, ex2_full before ex2_no_damping).
  - metric: path_jitter
    op: gt
    value_from: {run: vector_potential/ex2_full, factor: 1.25}
    claim: "Fig 9: without the normal damping the path is shakier than Fig 8's"
    figure: fig9

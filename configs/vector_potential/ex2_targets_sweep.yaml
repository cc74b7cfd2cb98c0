# Not a paper figure: how often does the Fig 8 controller (PPC + LAC + clamp + damping, band and gains of
# ex2_full.yaml) reach a target behind the rectangle without touching it? 200 seeded random targets below
# the band (y <= 0.45, the band reaches down to y = 0.5), x across the rectangle's length. The band's xi_r
# stays at (1.5, 0.8) for every target (the fields are solved once for the whole sweep); for targets far to
# the right the LAC still pulls toward x = 1.5 along the bottom face, so this measures that choice too.
extends: ex2_full.yaml
description: Fig 8 controller, 200 random targets behind the rectangle; fraction reached without penetration.
sweep:
  random:
    n: 200
    seed: 3
    parameters:
      controller.goal[0]: {low: 0.6, high: 6.0}
      controller.goal[1]: {low: -0.6, high: 0.45}
  save_timeseries: false
sim:
  t_final: 60.0        # as ex2_full (the detour of Fig 8 takes ~27 s)
  dt: 0.02
  record_dt: 0.1       # metrics only (no time series saved); 0.1 s resolves the clearance well enough
  batch_size: 100      # two batches: one per worker on 2 cores
figures:
  - type: workspace_targets
    id: ex2_targets
    caption: "Targets behind the rectangle under the Fig 8 controller, coloured by outcome."
expect:
  - metric: collided
    op: eq
    value: false
    over: all
    claim: "(sweep) no target's run penetrates the rectangle"
    figure: ex2_targets
  # Measured (seed 3): 60 of 200 targets (30 %) reached, none collided (59 with the earlier a1 = 2); the
  # reached ones are every target with x below about 2.4 and 3 further right. For targets further right
  # the PD's push to the right along the top face beats the LAC (alpha_2 V2t ~ 0.75 N at the clamped rest
  # point) and the gripper stalls on the top face, or (landing right of xi_n) it goes round the right end
  # on a long swing not finished in 60 s. xi_r, xi_n belong to the target (Gamma_T is where u_g reaches
  # THE target); one field set tuned for (1.5, -0.3) does not serve them all. The bound below is that
  # measured fraction rounded down, a regression check, not a paper claim.
  - metric: reached
    op: ge
    value: 0.25
    over: mean
    claim: "(sweep, finding) the Fig 8 field set reaches >= 25 % of the targets behind the rectangle (x <~ 2.4)"
    figure: ex2_targets

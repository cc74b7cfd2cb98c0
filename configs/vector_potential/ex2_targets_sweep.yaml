# Not a paper figure: the Fig 8 controller (PPC + LAC + clamp + damping, reading and gains of ex2_full.yaml)
# over 60 seeded random targets behind the rectangle: x in [1, 5] (both halves), y in [-0.6, 0.45] (below
# the band, which reaches down to y = 0.5). Only controller.goal changes from point to point: Gamma_T,
# Gamma_o, xi_r, xi_n and the clamp's extent are derived per target (pfnav/control/partition.py) on one
# field solve, so the 60 targets run as one batch per worker.
extends: ex2_full.yaml
description: Fig 8 controller, 60 random targets behind the rectangle; rates of reached and penetrated.
sweep:
  random:
    n: 60
    seed: 3
    parameters:
      controller.goal[0]: {low: 1.0, high: 5.0}
      controller.goal[1]: {low: -0.6, high: 0.45}
  save_timeseries: false
sim:
  record_dt: 0.1       # metrics only (no time series saved); 0.1 s resolves the clearance well enough
  batch_size: 30       # two batches: one per worker on 2 cores
figures:
  - type: workspace_targets
    id: ex2_targets
    caption: "Targets behind the rectangle under the Fig 8 controller, coloured by outcome."
expect:
  - kind: paper
    metric: collided
    op: eq
    value: false
    over: rate
    min_rate: 1.0
    claim: "(sweep) Fig 8's controller never penetrates the rectangle, whatever the target behind it"
    quote: "It smoothly deflects the motion away from the obstacles in a manner that prevents collision"
    figure: ex2_targets
  - kind: paper
    metric: reached
    op: eq
    value: true
    over: rate
    min_rate: 0.9
    claim: "(sweep) Fig 8's controller reaches the target from >= 90 % of the targets behind the rectangle"
    quote: "the LAC yanked the arm from the local equilibrium zone and drove it around the obstacle so that u_g was able to sweep it to the target"
    figure: ex2_targets

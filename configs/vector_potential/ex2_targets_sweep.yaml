# Not a paper figure: the Fig 8 controller (PPC + LAC + clamp + damping, reading and gains of ex2_full.yaml)
# over 60 seeded random targets behind the rectangle: x in [1, 5] (both halves), y in [-0.6, 0.45] (below
# the band, which reaches down to y = 0.5). Only controller.goal changes from point to point: Gamma_T,
# Gamma_o, xi_r, xi_n and the clamp's extent are derived per target (pfnav/control/partition.py) on one
# field solve, so the 60 targets run as one batch per worker.
extends: ex2_full.yaml
description: Fig 8 controller, 60 random targets behind the rectangle; rates of reached and penetrated.
analysis: null       # a sweep reports the engine's metrics (motion.* is a single-run analysis)
sweep:
  random:
    n: 60
    seed: 3
    parameters:
      controller.goal[0]: {low: 1.0, high: 5.0}
      controller.goal[1]: {low: -0.6, high: 0.45}
  save_timeseries: false
sim:
  # dt 0.04 (the single runs use 0.02): checked on the Fig 8 sweep, the same reached / collided verdict at
  # all 60 targets, clearances within 7.6 mm (2 cm clearance, on the samples then: 34/60 at 0.04, 33/60 at 0.02); 2.5x faster.
  dt: 0.04
  record_dt: 0.1       # metrics only (no time series saved)
  batch_size: 30       # two batches: one per worker on 2 cores
figures:
  - type: workspace_targets
    id: ex2_targets
    caption: "Targets behind the rectangle under the Fig 8 controller, coloured by outcome."
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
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
  - kind: finding
    metric: min_clearance
    op: ge
    value: 0.02
    over: rate
    min_rate: 0.4
    max_rate: 0.7
    claim: "(sweep) Fig 8's >= 2 cm clearance (shipped target: 4.4 cm) holds for only part of the targets"
    quote: "the LAC yanked the arm from the local equilibrium zone and drove it around the obstacle"
    note: "Measured (seed 3): 26/60 targets keep >= 2 cm over every integration step (34/60 when only the
      0.1 s samples counted, before MetricStream.between), the smallest clearance is 3.0 mm (none touches).
      The closest approaches are at the convex corner where the arm leaves Gamma_o (the bottom-left one
      for targets going round the left end): u_g and the LAC both pull the arm round it, e.g. target
      (3.25, -0.03): 1.8 mm at (0.598, 0.807), t = 15.4 s, moving down the left face at 0.5 m/s. The
      normal damping gain (not given by the paper) moves the rate but does not make it 60/60 (on the 0.1 s samples): 34/60 at
      b = 2 (shipped), 36/60 at b = 4, 47/60 at b = 8 (reached 57, 56, 57 of 60; 0 penetrations each
      time). The PD's push into the left face near that corner is 1.05 N for (3.25, -0.03) (radially
      kp (r_d - r) = 0.5 (3.25 - 1.0)), as large as the PPC's static gain a0; a static gain that dominates it (harmonic_ppc and harmonic_clamp
      `dominate: 1`: alpha_1'' = a0 + |Q_n . f_g|, a0 = 1 kept) gives 53/60 (smallest 1.6 cm; reached
      57/60, 0 penetrations), but at the shipped target Fig 9's heading variation then falls below Fig 8's
      (12.2 vs 15.8 rad), its path jitter to 1.26x Fig 8's, and Fig 10's LAC acts 0 s: not shipped. The
      PPC, clamp and damping gains are not retuned per target."
    figure: ex2_targets
  - kind: finding
    metric: final_goal_error
    op: le
    value: 0.03
    over: rate
    min_rate: 1.0
    claim: "(sweep) the targets not reached in 100 s (x > 4.5) end within 3 cm of the target"
    quote: "so that u_g was able to sweep it to the target"
    note: "Measured: the 3 of 60 targets not reached within 1 cm lie at x = 4.57-4.89 and end 1.1-2.5 cm
      away at t = 100 s: the joint PD's theta motion at r ~ 5 is an oscillation of period ~40 s
      (r^2 theta'' + 3 theta' + 0.5 theta), so the last centimetres take longer than the run."
    figure: ex2_targets

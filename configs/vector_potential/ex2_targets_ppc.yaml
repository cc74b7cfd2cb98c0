# Not a paper figure: the Fig 7 controller (PPC only; reading and gains of ex2_full.yaml) over the same 60
# targets as ex2_targets_sweep.yaml: how often is the arm held off the rectangle and trapped short of the
# target? Its end points are what ex2_targets_no_clamp.yaml compares Fig 10's with, target by target.
extends: ex2_ppc.yaml
description: Fig 7 controller, 60 random targets behind the rectangle; rates of penetration and trapping.
sweep:
  random:
    n: 60
    seed: 3
    parameters:
      controller.goal[0]: {low: 1.0, high: 5.0}
      controller.goal[1]: {low: -0.6, high: 0.45}
  save_timeseries: false
sim:
  dt: 0.04             # as ex2_targets_sweep.yaml (the check of dt 0.04 against 0.02 is described there)
  record_dt: 0.1
  batch_size: 30
figures:
  - type: workspace_targets
    id: ex2_targets_ppc
    caption: "Targets behind the rectangle under the Fig 7 controller (PPC only), coloured by outcome; x:
      where each run ended (on the top face)."
    end_points: true
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    metric: collided
    op: eq
    value: false
    over: rate
    min_rate: 1.0
    claim: "(sweep) Fig 7's PPC never lets the gripper into the rectangle, whatever the target behind it"
    quote: "As can be seen the radial force field successfully prevented the gripper from colliding with the obstacle."
    figure: ex2_targets_ppc
  - kind: paper
    metric: final_goal_error
    op: ge
    value: 0.5
    over: rate
    min_rate: 0.9
    claim: "(sweep) with the PPC alone the gripper settles short of the target for >= 90 % of the targets"
    quote: "However, motion bounced back and forth on the surface till it finally settled short of reaching its target."
    figure: ex2_targets_ppc
  - kind: paper
    metric: obstacle_bounces.rect
    op: ge
    value: 2
    over: rate
    min_rate: 0.9
    claim: "(sweep) ... after bouncing (>= 2 sign changes of the normal velocity) for >= 90 % of the targets"
    quote: "However, motion bounced back and forth on the surface till it finally settled short of reaching its target."
    figure: ex2_targets_ppc

# Not a paper figure: the Fig 10 controller (PPC + LAC, no clamp, no damping; reading and gains of
# ex2_full.yaml) over the same 60 targets as ex2_targets_sweep.yaml: how often is the arm trapped short
# of the target without penetrating, and how often does the LAC act for more than a second?
extends: ex2_no_clamp.yaml
description: Fig 10 controller, 60 random targets behind the rectangle; rates of trapped and LAC action.
sweep:
  random:
    n: 60
    seed: 3
    parameters:
      controller.goal[0]: {low: 1.0, high: 5.0}
      controller.goal[1]: {low: -0.6, high: 0.45}
  save_timeseries: false
sim:
  record_dt: 0.1
  batch_size: 30
figures:
  - type: workspace_targets
    id: ex2_targets_no_clamp
    caption: "Targets behind the rectangle under the Fig 10 controller (no clamp), coloured by outcome."
expect:
  - kind: paper
    metric: collided
    op: eq
    value: false
    over: rate
    min_rate: 1.0
    claim: "(sweep) Fig 10's controller never penetrates the rectangle"
    quote: "It smoothly deflects the motion away from the obstacles in a manner that prevents collision"
    figure: ex2_targets_no_clamp
  - kind: paper
    metric: final_goal_error
    op: ge
    value: 0.5
    over: rate
    min_rate: 0.9
    claim: "(sweep) without the clamp the arm is trapped short of the target for >= 90 % of the targets"
    quote: "therefore trapping the robot in a local minima"
    figure: ex2_targets_no_clamp

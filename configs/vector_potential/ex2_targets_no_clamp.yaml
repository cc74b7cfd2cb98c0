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
  # dt 0.04 (the single runs use 0.02): checked on the Fig 8 sweep, the same reached / collided verdict at
  # all 60 targets, clearances within 7.6 mm (2 cm clearance, on the samples then: 34/60 at 0.04, 33/60 at 0.02); 2.5x faster.
  dt: 0.04
  record_dt: 0.1
  batch_size: 30
figures:
  - type: workspace_targets
    id: ex2_targets_no_clamp
    caption: "Targets behind the rectangle under the Fig 10 controller (no clamp), coloured by outcome; x:
      where each run ended, o: where the same target's Fig 7 run (ex2_targets_ppc) ended."
    end_points: true
    ends_of: vector_potential/ex2_targets_ppc
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    metric: collided
    op: eq
    value: false
    over: rate
    min_rate: 1.0
    claim: "(sweep) Fig 10's controller never penetrates the rectangle"
    quote: "It smoothly deflects the motion away from the obstacles in a manner that prevents collision"
    figure: ex2_targets_no_clamp
  # Trapped short of the target and beyond Gamma': what the PPC-only controller (ex2_targets_ppc) does at the
  # same targets, from the same rest points (see the end-point finding): findings, not Fig 10 reproduced.
  - kind: finding
    metric: final_goal_error
    op: ge
    value: 0.5
    over: rate
    min_rate: 0.9
    note: "Measured (seed 3): 60/60, as ex2_targets_ppc (Fig 7's controller) at the same targets."
    claim: "(sweep) without the clamp the arm is trapped short of the target at >= 90 % of the targets, as with the PPC alone"
    quote: "therefore trapping the robot in a local minima"
    figure: ex2_targets_no_clamp
  - kind: finding
    metric: final_clearance
    op: ge
    value: 0.15
    over: rate
    min_rate: 0.9
    note: "Measured (seed 3): 60/60, at the PPC-only rest points (0/60 end >= 0.1 m from them)."
    claim: "(sweep) without the clamp the arm ends beyond Gamma' at >= 90 %, where the PPC alone ends too"
    quote: "As a result the field from u_g pushed the arm outside the region of efficacy of the LAC"
    figure: ex2_targets_no_clamp
  # "Trapped somewhere else than Fig 7": each target's end point against the same target's Fig 7 end point
  # (ex2_targets_ppc.yaml, the same 60 points; rows paired by index and target).
  - kind: finding
    metric: end_distance_from_fig7
    op: ge
    value: 0.1
    distance_from: {run: vector_potential/ex2_targets_ppc, metrics: [final_state.x, final_state.y]}
    over: rate
    max_rate: 0.1
    claim: "(sweep) Fig 10 trapped >= 0.1 m from the same target's Fig 7 end point at only a few targets"
    quote: "As a result the field from u_g pushed the arm outside the region of efficacy of the LAC therefore trapping the robot in a local minima"
    note: "Measured (seed 3): 0 of 60 targets (95 % Wilson 0-6 %); Fig 10's and Fig 7's end points are at
      most 8 mm apart. PD + PPC have one rest point per target, beyond Gamma' (u_g's push into the face at
      rest, 0.03-0.50 N, is below a0 / 2 = 0.5 N), where the LAC is zero: both runs end there. The readings
      tried to trap the arm elsewhere are listed in ex2_no_clamp.yaml; the best, a barrier-shaped static
      PPC (a0 = 0.2), ends >= 0.1 m from its own Fig 7 end at 21/60 (LAC >= 1 s at 27/60, 10/60 reach)."
    figure: ex2_targets_no_clamp
  - kind: finding
    metric: term_active_time.lac
    op: ge
    value: 1.0
    over: rate
    max_rate: 0.1
    claim: "(sweep) the LAC acts for a second or more before the arm is pushed out at only a few targets"
    quote: "As a result the field from u_g pushed the arm outside the region of efficacy of the LAC"
    note: "Measured (seed 3): 1 of 60 targets (LAC 33 s); at the other 59 it acts 0-0.6 s, during the
      landing only: u_g's push into the top face at the rest point (0.03-0.5 N) is below a0 / 2, so the
      PPC holds the arm beyond Gamma' and only the landing's momentum takes it inside. With the static PPC
      gain made u_g-dependent (alpha_1'' = 0.2 + |Q_n . f_g|, a1 = 5) Fig 10 at the shipped target is
      trapped 0.31 m from Fig 7's end after 27 s of LAC action, but then Fig 8 goes through the
      rectangle at (4.5, -0.3) and stalls at (3, 0): rejected."
    figure: ex2_targets_no_clamp

# Fig 10: PPC + LAC only (no clamp, no damping): "the field from u_g pushed the arm outside the region of
# efficacy of the LAC therefore trapping the robot in a local minima." Reading and gains as in
# ex2_full.yaml. The LAC (`plateau` profile) acts between Gamma and Gamma' = {V1n = C/2} only (the figure
# draws Gamma' dotted and the samples where the LAC acts in orange).
# What happens (shipped target): the gripper lands on the top face near x = 1.95; the landing carries it
# inside Gamma' (closest approach 0.135 m from the face, Gamma' at 0.150 m) and the LAC acts for ~0.6 s,
# pushing it left along the face. The PPC then bounces it back out and u_g holds it out: at rest
# a0 V2n = u_g's push into the face (~0.34 N) < a0 / 2, so the rest point lies beyond Gamma' (0.198 m
# from the face), where the LAC's strength is 0, and without the clamp nothing pulls it back in. On the
# top face PD + PPC have ONE rest point (pfnav/control/partition.py finds one sink per target; PPC-only
# runs started at rest all round the band end there), so beyond Gamma' the gripper slides back to Fig 7's
# local minimum: Fig 10 ends where Fig 7 ends. The findings below record it.
extends: _ex2_base.yaml
description: PPC + LAC without the clamp; the LAC acts during the landing, then the gripper is pushed out
  of its region and trapped on the top face.
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
    - type: harmonic_ppc
      name: ppc
      band: &band {width: 0.3, spacing: 0.02, C: 1.0, u_g: {kp: 0.5, space: joint}}
      a0: 1.0
      a1: 2.5
    - {type: harmonic_lac, name: lac, band: *band, gain: 1.5, dominate: 1.0, profile: plateau}
figures:
  - type: workspace_path
    id: fig10
    caption: "Figure-10 PPC+LAC controls only"
    extent: [-0.5, 6.8, -0.6, 2.6]   # the paper's view of the workspace (the rectangle and the start)
    clearance: true      # distance to the rectangle vs time, with Gamma_delta and Gamma' (bounces, "pushed out")
    highlight_term: lac  # the samples where the LAC acts (u_lac != 0), from the time series
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    metric: collided
    op: eq
    value: false
    claim: "Fig 10: no penetration"
    quote: "It smoothly deflects the motion away from the obstacles in a manner that prevents collision"
    figure: fig10
  # What the paper says of Fig 10 is a mechanism: the LAC acts, u_g pushes the arm out of the LAC's region,
  # and the arm is trapped in a local minimum of its own. Ending beyond Gamma', short of the target and at
  # rest is what the PPC-only run (Fig 7, ex2_ppc) does as well, from the same rest point: those three hold
  # but cannot tell the LAC is there (issue 19 item 1), so they are findings that record where Fig 10 ends.
  # The claims PPC-only cannot pass, the LAC acting >= 1 s and the end >= 0.1 m from Fig 7's, fail: Fig 10
  # is not reproduced (the readings tried are listed in the end-point finding below).
  - kind: finding
    metric: final_clearance
    op: ge
    value: 0.15
    claim: "Fig 10 ends beyond Gamma' (0.150 m from the top face), as Fig 7 (PPC only) does: not the LAC's doing"
    quote: "As a result the field from u_g pushed the arm outside the region of efficacy of the LAC"
    note: "Measured 0.198 m, Fig 7's rest clearance too (ex2_ppc: 0.198 m). The landing takes the arm inside
      Gamma' (closest 0.136 m; Fig 7's landing: 0.135 m), the LAC acts 0.54 s, the PPC bounces it out."
    figure: fig10
  - kind: finding
    metric: final_goal_error
    op: ge
    value: 0.5
    claim: "Fig 10 settles short of the target, at Fig 7's local minimum (the same rest point)"
    quote: "therefore trapping the robot in a local minima"
    note: "Measured: at rest (|theta'| < 1e-3) at (1.433, 1.398), 1.7 m from the target, 5e-14 m from Fig 7's end."
    figure: fig10
  - kind: finding
    metric: term_active_time.lac
    op: lt
    value: 1.0
    claim: "Fig 10: the LAC acts for less than a second (the issue asks for seconds)"
    quote: "As a result the field from u_g pushed the arm outside the region of efficacy of the LAC"
    note: "Measured: the LAC acts for 0.6 s, during the landing only (peak |u_lac| 0.23). At rest u_g's push
      into the top face (0.34 N) is below a0 / 2 = 0.5 N, so the PPC holds the gripper beyond Gamma'; only the
      landing's momentum takes it inside. A PPC weak enough to let it rest inside Gamma' (a0 < 0.68) let
      targets of the sweep through the rectangle (a0 = 0.6: 39 of 200 in the earlier sweep). Making the
      static gain u_g-dependent instead (alpha_1'' = 0.2 + |Q_n . f_g|, a1 = 5; harmonic_ppc `dominate`) lets
      it rest inside Gamma' here: the LAC then acts 27 s and the arm is trapped at (1.16, 1.39), 0.31 m from
      Fig 7's end, but Fig 8 goes through the rectangle at (4.5, -0.3) and stalls at (3, 0): rejected."
    figure: fig10
  # Fig 10's difference from Fig 7, as the paper states it: the end points (ex2_ppc, the same target).
  - kind: finding
    metric: end_distance_from_fig7
    op: lt
    value: 0.1
    distance_from: {run: vector_potential/ex2_ppc, metrics: [final_state.x, final_state.y]}
    claim: "Fig 10 ends within 0.1 m of Fig 7's end point (the paper: trapped in a local minimum of its own)"
    quote: "therefore trapping the robot in a local minima"
    note: "Measured: Fig 10 ends at (1.433, 1.398), Fig 7 at (1.433, 1.398), 5e-14 m apart (60 targets of
      ex2_targets_no_clamp: 0/60 end >= 0.1 m from their Fig 7 end, at most 8 mm). Why: PD + PPC have one
      rest point per target (pfnav/control/partition.py: one sink; PPC-only runs from rest at 58 points round
      the band all end there) and beyond Gamma' the LAC is zero, so a trap elsewhere needs the LAC to act AT
      the rest point, i.e. the rest point inside Gamma': u_g's push into the face p > a0 / 2. At the Fig 7
      rest p = 0.03-0.50 N over the 60 targets (median 0.08 N), a0 / 2 = 0.5 N. Readings tried: (a) eq 9's
      printed data (V2t = 1 on Gamma and Gamma', 0 on Gamma_delta, so the LAC acts beyond Gamma'): Fig 10
      goes round and REACHES the target (LAC 11 s); (b) a u_g-dependent static PPC (alpha_1'' = 0.2 +
      |Q_n . f_g|, a1 = 5) with the `inner` LAC: trapped at (1.009, 1.330), 0.43 m from Fig 7's end, the
      LAC acting to the end (92 s) where its ramp balances u_g's pull back, but Fig 8 then enters the
      rectangle at 24 of 60 targets (e.g. (3.6, 0.0): through the top face at x = 4.1, t = 9.6 s, a 0.3 N
      PPC against a 2 N LAC); with the `plateau` LAC it chatters at the ramp (54 sign changes of the normal
      velocity, not at rest after 100 s). Neither is shipped. (c) A barrier-shaped static PPC, alpha_1 V2n /
      (1.1 - V2n) with a0 = 0.2 (harmonic_ppc `static_profile: barrier`), the clamp's gain kept at 1: here
      the LAC acts 34 s and the arm ends at (0.94, 1.33), 0.52 m from that reading's Fig 7 end, and Figs 7-9
      keep over the 60 targets, but Fig 10 holds at 21/60 targets only (configs/vector_potential/README.md)."
    figure: fig10

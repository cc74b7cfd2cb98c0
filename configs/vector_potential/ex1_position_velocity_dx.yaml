# Fig 3.3's controller (position PPC eq 18 with the printed k = 1, velocity PPC eq 19) over the band widths
# dx that Fig 4 sweeps (the paper gives no dx for Fig 3.3; ex1_position_velocity.yaml takes 0.2): does
# "x >= 0 and x' >= -0.2 at all times" hold whatever dx? (issue 19 item 4)
extends: ex1_position_velocity.yaml
description: Fig 3.3 (position and velocity constrained) for several position-PPC band widths dx.
sweep:
  grid:
    constraints[0].ppc.width: [0.1, 0.2, 0.4, 0.8]
figures:
  - type: sweep_overlay
    id: fig3_3_dx
    caption: "Not in the paper: Figure-3.3's controller for the band widths dx of Figure-4."
    column: x
    parameter: constraints[0].ppc.width
    parameter_label: "dx"
    ylabel: "x"
sim:
  t_final: 40.0        # as Fig 4 (ex1_position_dx): x(t) still decreases at 20 s for dx = 0.1 (8 mm there)
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    quote: "Figure-3.3 show the response when both the position and speed are constrained not go below X=0 and X'=-0.2."
    metric: state_min.v
    op: ge
    value: -0.2
    over: rate
    min_rate: 1.0
    claim: "Fig 3.3 for every dx of Fig 4 (0.1-0.8): x' >= vc = -0.2 at all times"
    figure: fig3_3_dx
  - kind: finding
    quote: "Figure-3.3 show the response when both the position and speed are constrained not go below X=0 and X'=-0.2."
    metric: state_min.x
    op: ge
    value: 0.0
    over: rate
    min_rate: 0.75
    max_rate: 0.75
    claim: "Fig 3.3 for the dx of Fig 4: x >= 0 at 3 of 4 widths (dx = 0.1, 0.2, 0.4), not at dx = 0.8"
    note: "Measured min x over 40 s = +0.0012, +9e-5, +2e-7 (x still decaying to 0 from above) and -0.0021
      (a dip at t ~ 4 s) for dx = 0.1, 0.2, 0.4, 0.8 with the printed
      k = 1 (alpha_1 = (k/dx)|x'| V_n): the velocity PPC caps |x'| at 0.2, and the position PPC removes k/2 of
      speed over the band while the spring term adds more over a wider one (as in Fig 4 with k = 1, where
      every dx dips: ex1_position_dx_paper_gain)."
    figure: fig3_3_dx
  - kind: paper
    quote: "to a final point X(inf)=0 without crossing the X=0 axis"
    metric: final_goal_error
    op: le
    value: 0.01
    over: rate
    min_rate: 1.0
    claim: "Fig 3.3 for every dx of Fig 4: x -> 0 (|x(40 s)| <= 1 cm)"
    figure: fig3_3_dx

# Finding, not a paper figure: the position PPC of eq 18 with the paper's printed gain k = 1 does not keep
# x >= 0 for the xi = 0.3 mass (it removes only k/2 = 0.5 of speed over the band, the spring term adds
# more over a wider band; the mass arrives at up to 0.67). Measured: min x = -0.038, -0.042, -0.055, -0.090
# for dx = 0.1, 0.2, 0.4, 0.8 (the dip grows with dx); the smallest k keeping x >= 0 is 1.12, 1.13, 1.20,
# 1.43 (bisection on k). This is why ex1_position_dx (Figs 4-5) uses k = 2. The claims pin the measured dips.
extends: ex1_position_dx.yaml
description: Position-only PPC with the paper's printed gain k = 1 (documents the violation).
constraints:
  - type: position_bound
    name: ppc_x
    bound: 0.0
    side: lower
    ppc: {width: 0.2, gain: 1.0}
figures: []
sim:
  t_final: 10.0        # the dip happens in the first 5 s; the convergence claims live in ex1_position_dx
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: finding
    metric: state_min.x
    op: approx
    value: -0.0897
    abs: 0.003
    over: min
    claim: "Fig 4 with the printed k = 1: the deepest dip (dx = 0.8) is x = -0.090, not x >= 0"
    quote: "to a final point X(inf)=0 without crossing the X=0 axis"
    note: "With alpha_1 = (k/dx)|x'| V_n and k = 1.0 (eq 18 as printed), min x = -0.038, -0.042, -0.055,
      -0.090 for dx = 0.1, 0.2, 0.4, 0.8; the smallest k that keeps x >= 0 is 1.12-1.43. Reading
      alpha_1 without the V_n factor (ex1_position_flat) keeps x >= 0 for dx <= 0.4 with k = 1."
    figure: fig4
  - kind: finding
    metric: state_min.x
    op: approx
    value: -0.0382
    abs: 0.003
    over: max
    claim: "Fig 4 with the printed k = 1: even the narrowest band (dx = 0.1) dips to x = -0.038"
    quote: "to a final point X(inf)=0 without crossing the X=0 axis"
    note: "The dip grows with dx (-0.038 at dx = 0.1 to -0.090 at dx = 0.8): the PPC removes k/2 of speed
      over the band while the spring term adds more over a wider band."
    figure: fig4

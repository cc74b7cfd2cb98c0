# Finding, not a paper figure: the alternative reading of eq 18 in which the printed V_n factor is dropped,
# u_x = alpha_1 = (k/dx)|x'| with k = 1 over the whole band [0, dx] (the printed V_n = [-1/dx X - 1] is
# garbled; without it the PPC removes k of speed over the band instead of k/2). Measured over the first
# 10 s: min x = +0.020, +0.018, +0.0075, -0.0012 for dx = 0.1, 0.2, 0.4, 0.8 (over 40 s x then decays to 0
# from above: still >= 0 for dx <= 0.4): x >= 0 holds with the printed k = 1 for dx <= 0.4.
extends: ex1_position_dx.yaml
description: Position-only PPC, eq 18 read without the V_n factor, printed gain k = 1.
constraints:
  - type: position_bound
    name: ppc_x
    bound: 0.0
    side: lower
    ppc: {width: 0.2, gain: 1.0, profile: flat}
figures: []
sim:
  t_final: 10.0        # the dip happens in the first 5 s; the convergence claims live in ex1_position_dx
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: finding
    metric: state_min.x
    op: ge
    value: 0.0
    over: rate
    min_rate: 0.75
    max_rate: 0.75
    claim: "Fig 4, eq 18 without V_n and k = 1: x >= 0 for dx = 0.1, 0.2, 0.4 (3 of 4), not for dx = 0.8"
    quote: "to a final point X(inf)=0 without crossing the X=0 axis"
    note: "min x = +0.020, +0.018, +0.0075, -0.0012 for dx = 0.1, 0.2, 0.4, 0.8 with alpha_1 = (k/dx)|x'|,
      k = 1, no V_n factor: this reading nearly satisfies the printed gain; the shipped Figs 4-5 keep the
      V_n reading (continuous force at x = dx) with k = 2."
    figure: fig4

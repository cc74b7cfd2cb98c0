# Finding, not a paper figure: the position PPC of eq 18 with the paper's printed gain k = 1 does not keep
# x >= 0 for the xi = 0.3 mass (it removes only k/2 = 0.5 of speed over the band; the mass arrives at
# up to 0.67). This is why ex1_position_dx (Figs 4-5) uses k = 2. The claim below records the violation
# from the simulated data, so a change in the PPC law that silently fixes or worsens it shows up.
extends: ex1_position_dx.yaml
description: Position-only PPC with the paper's printed gain k = 1 (documents the violation).
constraints:
  - type: position_bound
    name: ppc_x
    bound: 0.0
    side: lower
    ppc: {width: 0.2, gain: 1.0}
figures: []
expect:
  - metric: state_min.x
    op: lt
    value: 0.0
    over: all
    claim: "(finding) with the printed k = 1, x dips below 0 for every dx: k/2 < sup|x'|"

# Figs 4 and 5: position only constrained (x >= 0, eq 18) for several PPC band widths dx, xi = 0.3,
# with the critically damped free response (ex1_critical) for comparison.
#
# The paper does not list its dx values; we sweep dx = 0.1 ... 0.8.
#
# Gain k of alpha_1 = (k/dx)|x'| (eq 18). Along a trajectory in the band (v < 0), eq 18 plus u_g give
#   dv/dx = -(b + (k/dx)(1 - x/dx)) + x/|v|,
# so the PPC removes k/2 of speed over the band whatever dx is (plus b dx from the damping, minus what the
# spring term adds). With the paper's k = 1 the xi = 0.3 mass, which reaches |x'| = 0.67, is not stopped:
# x dips to about -0.04 for every dx (config ex1_position_dx_paper_gain shows it). We therefore take
# k = 2, from the same bound the paper uses for alpha_2, |x'| <= x(0) = 1: k/2 >= sup |x'| guarantees
# x >= 0. This is a documented deviation from the printed k = 1.0.
extends: _ex1_base.yaml
description: Position-only PPC for several band widths dx.
constraints:
  - type: position_bound
    name: ppc_x
    bound: 0.0
    side: lower
    ppc: {width: 0.2, gain: 2.0}   # alpha_1 = (k/dx)|x'| with k = 2 (see above); width swept below
sweep:
  grid:
    constraints[0].ppc.width: [0.1, 0.2, 0.4, 0.8]
figures:
  - type: sweep_overlay
    id: fig4
    caption: "Figure-4: response for different width of the PPC."
    column: x
    parameter: constraints[0].ppc.width
    parameter_label: "dx"
    ylabel: "x"
    references: {"free, xi = 1 (critically damped)": vector_potential/ex1_critical}
  - type: sweep_overlay
    id: fig5
    caption: "Figure-5: The corresponding torques."
    column: u
    parameter: constraints[0].ppc.width
    parameter_label: "dx"
    ylabel: "control force u = u_g + u_x"
expect:
  - metric: state_min.x
    op: ge
    value: 0.0
    over: all
    claim: "Fig 4: x >= 0 for every dx shown"
    figure: fig4
  - metric: final_goal_error
    op: le
    value: 0.01
    over: all
    claim: "Fig 4: the position-constrained system still converges to X = 0 for every dx"
    figure: fig4

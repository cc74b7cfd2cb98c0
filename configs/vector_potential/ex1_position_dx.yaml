# Figs 4 and 5: position only constrained (x >= 0, eq 18) for several PPC band widths dx, xi = 0.3,
# with the critically damped free response (ex1_critical) for comparison.
#
# The paper does not list its dx values; we sweep dx = 0.1 ... 0.8.
#
# Gain k of alpha_1 = (k/dx)|x'| (eq 18). Along a trajectory in the band (v < 0), eq 18 plus u_g give
#   dv/dx = -(b + (k/dx)(1 - x/dx)) + x/|v|,
# so the PPC removes k/2 of speed over the band (plus b dx from the damping, minus what the spring term
# adds, which grows with dx). With the paper's k = 1 the xi = 0.3 mass, which reaches |x'| = 0.67, is not
# stopped: x dips to -0.038, -0.042, -0.055, -0.090 for dx = 0.1, 0.2, 0.4, 0.8, and the smallest k that
# keeps x >= 0 is 1.12, 1.13, 1.20, 1.43 (ex1_position_dx_paper_gain records it as a finding; the
# alternative reading without V_n, ex1_position_flat, keeps x >= 0 with k = 1 for dx <= 0.4). We take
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
sim:
  t_final: 40.0        # the paper claims X(inf) = 0; at 40 s |x| = 0.0031, 0.0010, 6e-5, 1e-7 (dx = 0.1 .. 0.8)
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    metric: state_min.x
    op: ge
    value: 0.0
    over: all
    claim: "Fig 4: x >= 0 for every dx shown (with k = 2, see above)"
    quote: "The navigation control is required to drive a mass (m) along the X-axis from an initial point X(0)=1 to a final point X(inf)=0 without crossing the X=0 axis."
    figure: fig4
  # "X(inf) = 0": x(t) still decreases at 20 s (0.0087 there at dx = 0.1); at 40 s the largest is 0.0031,
  # a factor 3 inside the 1 cm tolerance.
  - kind: paper
    metric: final_goal_error
    op: le
    value: 0.01
    over: all
    claim: "Fig 4: the position-constrained system converges to X = 0 for every dx (|x(40 s)| <= 1 cm)"
    quote: "to a final point X(inf)=0 without crossing the X=0 axis"
    figure: fig4
  - kind: check
    metric: term_peak_control.ppc_x
    op: gt
    value: 0.0
    over: all
    claim: "Fig 5: the position PPC's force acts in every run (the torques of Fig 5 include it)"
    note: "Fig 5 only shows the torques (no statement about them); this checks that the PPC force drawn
      in Fig 5 is non-zero for every dx, i.e. the constraint is active, not bypassed."
    figure: fig5

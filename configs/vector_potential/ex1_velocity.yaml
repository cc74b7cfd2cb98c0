# Fig 3.2: the velocity alone is constrained: x' >= vc = -0.2 (velocity PPC, eq 19).
extends: _ex1_base.yaml
description: Velocity constrained not to go below -0.2 with the velocity-space PPC.
constraints:
  - type: velocity_bound
    name: ppc_v
    bound: -0.2          # vc = -0.2
    side: lower          # keep x' >= vc; the PPC points to +x' (e_n = +1)
    ppc:
      # dv is not given in the paper. 0.05 (a quarter of |vc|) keeps the band narrow so the
      # constraint is felt only near vc; any dv > 0 works because alpha_2 dominates u_g in the band.
      width: 0.05
      # alpha_2 = 2 xi |vc| + 1 = 1.12 (eq 19 with |x'| <= x(0) = 1, as the paper argues)
      gain: 1.12
figures:
  - type: response_phase
    id: fig3_2
    caption: "Figure-3.2: Velocity alone constrained not to exceed -0.2"
    labels: {x: "x", v: "x'"}
    guides: {v: -0.2}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    quote: "In Figure-3.2 the response is shown when the speed alone is constrained not to go below v_c=-0.2 at all times."
    metric: state_min.v
    op: ge
    value: -0.2
    claim: "Fig 3.2: x' >= vc = -0.2 at all times"
    figure: fig3_2
  - kind: paper
    quote: "The navigation control is required to drive a mass (m) along the X-axis from an initial point X(0)=1 to a final point X(inf)=0"
    metric: final_goal_error
    op: le
    value: 0.01
    claim: "Fig 3.2: the constrained system still reaches X = 0"
    figure: fig3_2
  # Eq 19's V_n = 1 - (x' - vc)/dv is 1 only ON vc: while x' stays above vc the force is below alpha_2. This sees
  # the profile (with V_n dropped the force is alpha_2 whenever the band is entered) and holds by eq 19.
  - kind: check
    metric: term_peak_control.ppc_v
    op: lt
    value: 1.12
    claim: "Fig 3.2: the velocity PPC's force stays below alpha_2 = 1.12 (eq 19's V_n < 1 above vc)"
    note: "Measured 0.84 (x' down to -0.187 in the band [-0.2, -0.15]). Kills the velocity_bound ablation
      no_profile (force 1.12 at every entry of the band)."
    figure: fig3_2

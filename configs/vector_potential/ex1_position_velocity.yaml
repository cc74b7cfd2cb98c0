# Fig 3.3: both position (x >= 0) and velocity (x' >= -0.2) constrained (eqs 17-19).
extends: ex1_velocity.yaml
description: Position and velocity constrained with the combined position-velocity PPC (eq 12).
constraints:
  - type: position_bound
    name: ppc_x
    bound: 0.0           # keep x >= 0; the PPC points to +x
    side: lower
    ppc:
      # dx is not given for Fig 3.3; 0.2 lies in the range that Fig 4 sweeps.
      width: 0.2
      gain: 1.0          # alpha_1 = (k/dx)|x'| with k = 1 (eq 18)
  - type: velocity_bound
    name: ppc_v
    bound: -0.2
    side: lower          # eq 14 holds: vc * e_n = -0.2 <= 0 (points toward zero velocity)
    ppc: {width: 0.05, gain: 1.12}
figures:
  - type: response_phase
    id: fig3_3
    caption: "Figure-3.3: Both position and speed are constrained."
    labels: {x: "x", v: "x'"}
    guides: {x: 0.0, v: -0.2}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - kind: paper
    quote: "Figure-3.3 show the response when both the position and speed are constrained not go below X=0 and X'=-0.2."
    metric: state_min.x
    op: ge
    value: 0.0
    claim: "Fig 3.3: x >= 0 at all times (dx = 0.2; over Fig 4's dx it holds at 3 of 4, see ex1_position_velocity_dx)"
    figure: fig3_3
  - kind: paper
    quote: "Figure-3.3 show the response when both the position and speed are constrained not go below X=0 and X'=-0.2."
    metric: state_min.v
    op: ge
    value: -0.2
    claim: "Fig 3.3: x' >= vc = -0.2 at all times"
    figure: fig3_3
  - kind: paper
    quote: "to a final point X(inf)=0 without crossing the X=0 axis"
    metric: final_goal_error
    op: le
    value: 0.01
    claim: "Fig 3.3: x -> 0"
    figure: fig3_3
  # Eq 19's V_n = 1 - (x' - vc)/dv is 1 only ON vc: while x' stays above vc the force is below alpha_2. This sees
  # the profile (with V_n dropped the force is alpha_2 whenever the band is entered) and holds by eq 19.
  - kind: check
    metric: term_peak_control.ppc_v
    op: lt
    value: 1.12
    claim: "Fig 3.3: the velocity PPC's force stays below alpha_2 = 1.12 (eq 19's V_n < 1 above vc)"
    note: "Measured 0.84 (x' down to -0.187 in the band [-0.2, -0.15]). Kills the velocity_bound ablation
      no_profile (force 1.12 at every entry of the band)."
    figure: fig3_3

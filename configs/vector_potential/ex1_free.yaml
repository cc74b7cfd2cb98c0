# Fig 3.1: the free system (u_l = 0), xi = 0.3. A: x(t), x'(t); B: phase plane.
extends: _ex1_base.yaml
description: Unconstrained unit mass under PD control, damping ratio 0.3.
figures:
  - type: response_phase
    id: fig3_1
    caption: "Figure-3.1: unconstrained system, damping=0.3. A. Time domain response. B. Phase-Plane."
    labels: {x: "x", v: "x'"}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # Analytic overshoot of an underdamped 2nd-order step response: exp(-pi xi / sqrt(1 - xi^2)),
  # xi = 0.3 -> 0.37233; here the response starts at x = 1 and overshoots below 0, so min x = -0.37233.
  - kind: check
    note: "The paper states no number for Fig 3.1; the overshoot is the closed form of the free xi = 0.3
      response, so this checks the integrator and the PD, not a statement of the paper."
    metric: state_min.x
    op: approx
    value: -0.37233
    rel: 0.01
    claim: "Fig 3.1: the free response overshoots below 0 by exp(-pi xi/sqrt(1-xi^2)) = 0.372 (xi = 0.3)"
    figure: fig3_1
  - kind: check
    note: "The free response is the closed form of a damped oscillator (xi = 0.3: |x(20 s)| ~ e^-6 ~ 0.002):
      it reaches X = 0 by construction (issue 19 item 5)."
    quote: "A PD controller is used to drive the state to equilibrium in the unconstrained state space"
    metric: final_goal_error
    op: le
    value: 0.01
    claim: "Fig 3.1: the PD control drives the free system to X = 0"
    figure: fig3_1

# Reference for Fig 4: the critically damped free system (xi = 1, b = 2), "plotted for comparison".
extends: _ex1_base.yaml
description: Free unit mass under PD control, critically damped (xi = 1).
controller:
  terms:
    - {type: pd_goal, name: goal, kp: 1.0, kd: 2.0}   # xi = 1 -> b = 2
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # Closed form x(t) = (1 + t) e^{-t} never crosses 0.
  - kind: check
    note: "The closed form (1 + t) e^-t of the critically damped response never crosses 0: an integrator check."
    figure: fig4
    metric: state_min.x
    op: ge
    value: 0.0
    claim: "Fig 4 reference: the critically damped free response does not overshoot"

# The damped point mass of eqs 9-10 (point_mass_2d) in the attractive well alone (eqs 5, 7; no obstacle):
# an analytic solution that pins the plant's mass and damping. With mass m, damping kd (x'' = u/m - kd x')
# and u = -xi x: x'' + kd x' + (xi/m) x = 0, omega0 = sqrt(xi/m), zeta = kd / (2 omega0). From x(0) = 1 at
# rest the first undershoot below the target is exp(-pi zeta / sqrt(1 - zeta^2)).
# m = 2 kg (not the paper's unit mass on purpose: a plant that ignored m would pass at m = 1), kd = 1 /s,
# xi = 1 /s^2: omega0 = 0.7071 /s, zeta = 0.7071, undershoot exp(-pi) = 0.0432139 at t = 2 pi s.
paper: attractor_dynamics
description: Damped point mass in Khatib's quadratic well; undershoot against the closed form.
plant: {type: point_mass_2d, mass: 2.0, damping: 1.0}
controller:
  goal: [0.0, 0.0]
  goal_tolerance: 0.01
  terms:
    - {type: khatib_attractive, name: attractive, xi: 1.0}
initial: {x: 1.0, y: 0.0, vx: 0.0, vy: 0.0}
sim:
  t_final: 10.0
  dt: 0.01
  record_dt: 0.01            # the sampled minimum misses the true one by <= x'' (record_dt/2)^2 / 2 ~ 1e-6 m
  stop_at_goal: false
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - {kind: check, metric: state_min.x, op: approx, value: -0.0432139183, abs: 1.0e-5,
     claim: "Eqs 9-10 with m = 2, kd = 1, xi = 1: the first undershoot is exp(-pi zeta / sqrt(1 - zeta^2)) = 0.04321",
     note: "Closed form of the damped oscillator; RK4 at dt = 0.01 s is exact to ~1e-10 here, the 1e-5 tolerance covers the sampling."}

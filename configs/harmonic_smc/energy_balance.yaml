# Work-energy balance of the dynamic unicycle (eqs 2-3; issue 18 item 3), a physics check of the plant:
# E = m vC^2/2 + J omega^2/2 (from the plant spec, not from its code), E(t) - E(0) = integral of
# (tau_t - N_t) vC + (tau_r - N_r) omega dt (smc_reference.py, energy_metrics: the trapezoid rule on the
# samples, its error estimated from the power's second differences). The scenario's scene with a
# boundary layer of 0.5 (tau = -tau~ clip(s / 0.5, -1, 1): a continuous torque, so that a quadrature of
# the sampled power is meaningful; the sign law switches within a step) and every step recorded.
extends: _scene.yaml
name: harmonic_smc/energy_balance
description: "Work-energy balance of the unicycle plant (eqs 2-3) along the scenario's scene."
controller:
  goal: [0.0, 0.0]
  goal_tolerance: 0.02
  terms:
    - type: harmonic_smc
      name: smc
      a0: 0.2
      v0: 1.0
      c: 1.0
      tau_t: 2.5
      tau_r: 10.0
      R: 1.0
      R_max: 20.0
      h: 2.0
      delta_d: 1.0
      radius_gradient: true
      boundary_layer: 0.5
      terminal: true
      terminal_radius: 0.5
      terminal_accel: 0.1
      hold_radius: 0.01
analysis:
  type: smc_reference
  term: smc
sim:
  t_final: 25.0
  dt: 0.01
  record_dt: 0.01
expect:
  - {kind: check, metric: energy.residual_ratio, op: le, value: 1.0,
     note: "Tolerance: 6 x the trapezoid rule's estimated error (the sum of h^3 |P''| / 12 over the steps), which covers a jump of the power inside a step; it fails when the plant's code drops or flips N_t, N_r or m, J (the plant's ablations).",
     claim: "work-energy balance of eqs 2-3: |E(t) - E(0) - work| within the quadrature's error bound"}

# Fig-2 comparison, PFM with the linear heading law eq 14, 20 perturbed runs (see _fig2_comparison.yaml).
# F = F_a + F_r (eqs 6-7) at the robot centre, d measured from the rim of the same R = 0.2 m robot.
extends: _fig2_comparison.yaml
description: PFM heading law eq 14 + eq-27 speed (v >= 0) + stochastic force, 20 perturbed starts.
controller:
  terms:
    # Khatib gains of the Fig 3-4 analyses: xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m; k = 1 /s.
    - {type: pfm_heading, name: heading, law: linear, k: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    # Speed, eq 27, kept v >= 0 (eq 26 holds "for v > 0").
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2, min_speed: 0.0}
expect:
  - {kind: check, figure: fig2_comparison, metric: state_min.v, op: ge, value: -1.0e-6, over: all,
     claim: "The PFM speed stays >= 0 (eq 26 needs v > 0)",
     note: "Guaranteed by the min_speed projection of pfm_speed; shown to document the choice."}

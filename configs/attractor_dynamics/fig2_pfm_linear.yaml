# Fig-2 comparison, PFM with the linear heading law eq 14: same robot start, obstacle and target as fig7_nlad_approach.
# F = F_a + F_r (eqs 6-7) at the robot centre, d measured from the rim of the same R = 0.2 m robot.
extends: _fig2_scene.yaml
description: PFM heading law eq 14 with the eq-27 speed law in the Fig-2 scene.
controller:
  terms:
    # Khatib gains of the Fig 3-4 analyses: xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m (the repulsion acts
    # within 0.5 m of the obstacle surface); k = 1 (1/s).
    - {type: pfm_heading, name: heading, law: linear, k: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    # Speed, eq 27 (the polar form of eq 9): v' = |F| cos(phi - psi_F) - kd v, kd = 1 /s.
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
expect:
  - {metric: min_clearance, op: ge, value: 0.2, figure: fig2_comparison,
     claim: "Fig-2 scene: the PFM robot (same R = 0.2 m) does not collide (centre clearance >= R)"}
  # Measured: at the point where F reverses, eq 14 asks for a half turn; wrap(phi - psi_F) = +pi at the
  # jump (the (-pi, pi] convention) picks the turning side deterministically, the robot leaves the line
  # while turning and then goes around the obstacle to the target (reached at t = 15.1 s).
  - {metric: reached, op: eq, value: true, figure: fig2_comparison,
     claim: "Fig-2 scene: PFM eq 14 reaches the target here, by the deterministic side of its jump at psi_F + pi"}

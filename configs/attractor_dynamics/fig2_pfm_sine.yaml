# Fig-2 comparison, PFM with the sine heading law eq 15: same robot start, obstacle and target as fig7_nlad_approach.
# F = F_a + F_r (eqs 6-7) at the robot centre, d measured from the rim of the same R = 0.2 m robot.
extends: _fig2_scene.yaml
description: PFM heading law eq 15 with the eq-27 speed law in the Fig-2 scene.
controller:
  terms:
    # Khatib gains of the Fig 3-4 analyses: xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m (the repulsion acts
    # within 0.5 m of the obstacle surface); k = 1 (s/m, multiplied by |F|).
    - {type: pfm_heading, name: heading, law: sine, k: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    # Speed, eq 27 (the polar form of eq 9): v' = |F| cos(phi - psi_F) - kd v, kd = 1 /s.
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
expect:
  - {metric: min_clearance, op: ge, value: 0.2, figure: fig2_comparison,
     claim: "Fig-2 scene: the PFM robot (same R = 0.2 m) does not collide (centre clearance >= R)"}
  # Measured: eq 15 never leaves the symmetry line; the robot comes to rest at the critical point of U in
  # front of the obstacle (the saddle of khatib_critical_points.yaml): x = -0.485 m, 1.985 m from the target.
  - {metric: reached, op: eq, value: false, figure: fig2_comparison,
     claim: "Fig-2 scene: PFM eq 15 stops in front of the obstacle (the local minimum of U on the line)"}
  - {metric: state_max.y, op: le, value: 1.0e-9, figure: fig2_comparison,
     claim: "Fig-2 scene: PFM eq 15 stays on the symmetry line (one attractor, psi_F, on the line)"}

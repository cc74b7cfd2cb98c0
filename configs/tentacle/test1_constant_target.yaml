# Test 1 with eq 28 read literally: the constant target theta_T = q_T = pi/4 (a straight arm at 45 deg
# azimuth and 45 deg elevation) instead of eq 27's (pi/4) s (the default; see _base.yaml). No figures: it
# records that the controller reaches either reading of the target.
extends: _base.yaml
description: "Test 1 with eq 28's constant target pi/4 (the alternative reading)"
controller:
  terms:
    - {type: tentacle_gravity_compensation, name: gravity}
    - {type: tentacle_shape_pd, name: shape, k1: 12.5, k2: 1.58, target: constant, value: 0.7853981633974483}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - {kind: check, metric: arm.final_max_angle_error, op: le, value: 1.0e-4,
     claim: "Test 1 (eq 28 reading): the arm reaches the constant target shape theta = q = pi/4 (<= 1e-4 rad)",
     note: "the alternative reading of the target (eq 28), not the default; reaching it is guaranteed as in test 1"}
  - {kind: check, metric: arm.final_tip_to_target_tip, op: le, value: 1.0e-4,
     claim: "Test 1 (eq 28 reading): the tip ends within 0.1 mm of the target tip (0.4, 0.4, 0.566) m",
     note: "the alternative reading of the target (eq 28)"}

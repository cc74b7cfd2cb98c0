# The baseline of monte_carlo.yaml: the same 1000 scenes (same draws, seed and step), the same robot and
# controller, but a field that ignores both obstacles (harmonic_smc `obstacles: []`: straight to the goal,
# as threat_no_field.yaml). It measures the scenes, not the controller: how often they threaten. Its rates
# stand beside the avoiding robot's in configs/harmonic_smc/README.md.
extends: monte_carlo.yaml
name: harmonic_smc/monte_carlo_blind
description: "The Monte Carlo's scenes with an obstacle-blind robot: how often they threaten."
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
      boundary_layer: 0.0
      terminal: true
      terminal_radius: 0.5
      terminal_accel: 0.1
      hold_radius: 0.01
      obstacles: []
expect:
  # Closest approach < R + 1 m = 2 m between centres: the disc-obstacle gap min_clearance is the centre
  # distance minus the grown obstacle's extent toward the robot, which is at most the obstacle's
  # circumscribed radius plus the robot's (<= 0.5 + 0.5 m = R), so min_clearance < 1 m implies a centre
  # distance < 2 m (a conservative test of the issue's criterion).
  - {kind: check, metric: min_clearance, op: lt, value: 1.0, over: rate, min_rate: 0.8,
     note: "The scenes are drawn on a collision course with this robot: the draw, not the controller, is checked.",
     claim: "the scenes threaten: the blind robot comes within R + 1 m of an obstacle (gap < 1 m) in >= 80 % of them"}
  - {kind: check, metric: collided, op: eq, value: true, over: rate, min_rate: 0.5,
     note: "Without avoidance most scenes end in contact: the avoiding robot's <= 5 % is a test.",
     claim: "without avoidance the robot's disc touches an obstacle in >= 50 % of the scenes"}
  - {kind: check, metric: reached, op: eq, value: true, over: rate, min_rate: 0.95,
     note: "The blind robot drives through the obstacles (contact does not stop a run): it arrives, so the avoiding robot's arrival rates compare with a robot that loses no time.",
     claim: "the blind robot reaches the goal in >= 95 % of the scenes"}

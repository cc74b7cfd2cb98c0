# The obstacles are a real test: the same robot and scene, but the field ignores both obstacles
# (harmonic_smc `obstacles: []`, E = -(p - goal)/|p - goal|^2: straight to the goal). Obstacle 1 (circling
# the goal) then runs into the robot's path. The term is otherwise the scenario's (the paper test checks).
extends: _scene.yaml
description: "Field without obstacles: the robot drives straight into obstacle 1."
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
figures:
  - type: smc_trajectory
    id: threat_no_field
    caption: "Not in the paper: the scenario with a field that ignores the obstacles (straight to the goal); the robot runs into obstacle 1."
    security_circles: false
expect:
  - {kind: check, metric: collided, op: eq, value: true, figure: threat_no_field,
     note: "Shows that the scene is a test: without avoidance the robot's disc runs into obstacle 1.",
     claim: "without avoidance the robot collides: the scenario's obstacles do threaten its path"}
  - {kind: check, metric: obstacle_min_distance.obstacle1, op: lt, value: 0.0, figure: threat_no_field,
     note: "As above: obstacle 1 crosses the straight path when the robot is there.",
     claim: "without avoidance the robot's disc enters obstacle 1"}

# Ablation (not in the paper): the collision cone switched off, R~ = R = 1 m always: the static dipole of
# section III with the section VI switching, against the same moving obstacles. The term is otherwise the
# scenario's (the paper test checks). Its claims record what it measured, whatever the outcome.
extends: _scene.yaml
description: "Static security radius R~ = R (no collision cone) in the moving-obstacle scene."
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
      collision_cone: false
figures:
  - type: smc_trajectory
    id: static_radius
    caption: "Not in the paper: the scenario with the collision cone off (R~ = R = 1 m): the static dipole of section III against the moving obstacles."
    security_circles: false
expect:
  # Measured (dt 20 ms scan): 0.36 m between the robot's disc and obstacle 1 (the scenario: 1.3 m).
  - {kind: check, metric: collided, op: eq, value: false, figure: static_radius,
     note: "An ablation, not a paper statement: with R~ = R the robot still grazes past obstacle 1 in this scene.",
     claim: "with R~ = R the robot's disc still misses the obstacles in this scene"}
  - kind: paper
    metric: obstacle_min_distance.obstacle1
    op: le
    value_from: {run: harmonic_smc/scenario, factor: 0.5}
    figure: static_radius
    quote: "The proposed solution is to make the value of R vary, so that the robot trajectory is affected by the presence of the obstacle before, and the collision avoidance task becomes less difficult."
    claim: "the collision cone keeps the robot at least twice as far from obstacle 1 as the static radius does (it reacts earlier)"

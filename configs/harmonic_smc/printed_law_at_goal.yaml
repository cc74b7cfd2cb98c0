# The printed law at the goal: the scenario with the terminal mode off (harmonic_smc `terminal: false`):
# eqs 7-8 and 10-13 everywhere, no stop rule. The paper says the robot "reaches the goal point in finite
# time and then it stops"; with the printed law it does not: phi_d points at the goal, which turns ever
# faster as the robot nears it, the heading loop (turning authority tau_r~/J ~ 1 rad/s^2) cannot follow, and
# vd = sqrt(2 a0 zeta) stays > 0 off the goal, so the robot circles the goal instead of stopping.
extends: _scene.yaml
name: harmonic_smc/printed_law_at_goal
description: "The printed law (no terminal mode) at the goal: it does not stop there."
analysis:
  type: smc_reference
  term: smc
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
      terminal: false
      terminal_radius: 0.5
      terminal_accel: 0.1
      hold_radius: 0.01
figures:
  - type: smc_trajectory
    id: printed_law_at_goal
    caption: "Not in the paper: the scenario with the printed law at the goal (terminal mode off): the robot keeps moving near the goal."
    extent: [-2.0, 2.0, -2.0, 2.0]
    instants: [20.0, 30.0, 40.0, 50.0]
    robot_size: 0.08
    security_circles: false
expect:
  - kind: finding
    metric: reached
    op: eq
    value: false
    quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops."
    note: "With the printed law (no terminal mode, no stop rule) the robot is 0.39 m from the goal at 50 s, moving at 0.39 m/s and turning at 2.0 rad/s: it circles the goal. The reproduction's stop is the terminal mode's (scenario.yaml)."
    claim: "the printed law does not leave the robot at the goal"
  - kind: finding
    metric: arrival.final_speed
    op: gt
    value: 0.05
    quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops."
    note: "The printed law keeps vd = sqrt(2 a0 zeta) > 0 off the goal and the robot moving (measured |vC| = 0.39 m/s at 50 s)."
    claim: "the printed law does not stop the robot: |vC| > 0.05 m/s at 50 s"
  - kind: check
    metric: collided
    op: eq
    value: false
    note: "The printed law's path up to the goal region is the scenario's (the terminal mode acts only within 0.5 m of the goal)."
    claim: "up to the goal it still misses both obstacles"

# A hard scene (issue 20): the scene of an independent reimplementation, everything as in scenario.yaml but
# obstacle 1 starts at 244.86 deg on its 6 m orbit and turns clockwise at 0.15 rad/s (0.9 m/s), and
# obstacle 2 (the rectangle, here given as a polygon: its four corners) heads 28 deg at 0.75 m/s. At
# about 3.75 s the robot's ramp speed a0 t reaches obstacle 2's speed while both head about the same way:
# the relative velocity of eq 14 is ~0 and beta of eq 19 is 0/0. Unguarded, R~2 jumped to Rbar = 20 m at
# dt 10 ms (6.7 m at 5 ms) on the direction of a vanishing vector. The guard (harmonic_smc
# `relative_speed_floor`, 0.05 m/s): below that relative speed R~ = R (eq 20's branch; the distance then
# changes by < 5 cm/s, no trend to collide). hard_scene_fine.yaml runs it at 5 ms and compares.
extends: scenario.yaml
name: harmonic_smc/hard_scene
description: "Hard scene: obstacle 2 as fast as the ramping robot (relative velocity ~0, beta 0/0) and obstacle 1 turning clockwise across the path."
obstacles:
  - name: obstacle1
    shape: {type: grown, by: 0.5, shape: {type: circle, center: [-2.535709570444196, 5.4378467222199], radius: 0.5}}
    motion: {type: circular, pivot: [0.0, 0.0], angular_speed: -0.15, reference: [-2.535709570444196, 5.4378467222199],
             phase: 2.2664845666398366}
  - name: obstacle2
    shape: {type: grown, by: 0.5, shape: {type: polygon, vertices: [[-14.4, -4.3], [-13.6, -4.3], [-13.6, -3.7], [-14.4, -3.7]]}}
    motion: {type: linear, speed: 0.75, heading: 0.4886921905584123}  # 28 deg
figures:
  - type: smc_trajectory
    id: hard_scene
    caption: "Not in the paper: the hard scene (obstacle 2 as fast as the ramping robot, obstacle 1 turning clockwise at 0.15 rad/s)."
    extent: [-15.0, 10.0, -10.0, 10.0]
  - type: table_panels
    id: hard_scene_radii
    caption: "Not in the paper: the security radii in the hard scene (R~2 stays at R while the relative speed is below the 0/0 guard)."
    panels:
      - title: Security radius of the first obstacle
        ylabel: "$\\tilde R_1$ [m]"
        ylim: [0.0, 21.0]
        hlines: {"R": 1.0, "Rbar": 20.0}
        curves: [{column: radius_obstacle1, label: "$\\tilde R_1$"}]
      - title: Security radius of the second obstacle
        ylabel: "$\\tilde R_2$ [m]"
        ylim: [0.0, 21.0]
        hlines: {"R": 1.0, "Rbar": 20.0}
        curves: [{column: radius_obstacle2, label: "$\\tilde R_2$"}]
expect:
  - {kind: paper, metric: collided, op: eq, value: false, figure: hard_scene,
     quote: "As it is apparent, the robot correctly avoids the obstacles and reaches the goal point.",
     claim: "hard scene: the robot's disc never touches either obstacle"}
  - {kind: paper, metric: arrival.arrival_time, op: le, value: 40.0, figure: hard_scene,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "hard scene: it reaches the goal (within 2 cm, for good) within 40 s"}
  - {kind: paper, metric: sliding.s_r_median_abs, op: le, value: 0.05, figure: hard_scene,
     quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller.",
     claim: "hard scene: the median |s_r| after 1 s (before the terminal mode) <= 0.05 rad/s"}
  - {kind: check, metric: security_radius_max.obstacle2, op: le, value: 20.0, figure: hard_scene_radii,
     note: "Eqs 19-20 clip R~ to [R, Rbar]; the step-size independence is hard_scene_fine.yaml's claim.",
     claim: "hard scene: R2 stays bounded by Rbar through the 0/0 of beta"}
  - {kind: check, metric: collision_cone.obstacle2.fraction_agree, op: eq, value: 1.0, figure: hard_scene_radii,
     note: "R~2 grows exactly where obstacle 2 and the robot close in (measured dr/dt), also around the 0/0.",
     claim: "hard scene: R2 is raised exactly where obstacle 2 and the robot approach each other"}
  # Section VI's blend exists to stop "a chattering-like behavior" of the trajectory when the nearest
  # obstacle switches often. Measured as the path's total turning (heading_variation, the sum of |heading
  # change| between samples): a path that skirts both obstacles and returns to its course turns less than
  # one full turn in all. This scene never brings d1 and d2 close for long, so it cannot tell the blend
  # from hard switching: at 10 ms 3.24 rad with the blend, 3.25 rad with Delta_d-bar = 0 (no_blend; the
  # 10.7 rad once quoted here was the scenario's, at 20 ms). blend_gap.yaml exercises the blend.
  - {kind: paper, metric: heading_variation, op: le, value: 6.283185307179586, figure: hard_scene,
     quote: "if in a time interval the values of d for different obstacles are very close to each other, the switchings could be too frequent, and this could make the trajectory of the robot present a chattering-like behavior.",
     note: "The blend of section VI is the paper's remedy; the claim is that the blended field's path has no chattering: its total turning is below one full turn (2 pi rad).",
     claim: "no chattering-like path: the robot's total turning over the run <= 2 pi rad"}

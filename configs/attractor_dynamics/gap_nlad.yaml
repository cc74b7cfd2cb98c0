# A scene where eq 24's obstacle term binds (issue 21 item 2): two discs of radius 0.1 m at (0, +-0.45),
# 0.70 m apart surface to surface, the target (1.2, 0) behind the gap, the NLAD robot of the Fig-2 scene
# (R = 0.2 m, the same terms and values as fig2_nlad.yaml) starting 1.8 m before the gap, facing it.
# Through the gap each rim passes within 0.15 m of a disc: the closest sensor reading drops below
# v_max / psi_dot_max = 0.2 m, where V_obs = psi_dot_max d_min < v_max = V_tar, so eq 24's obstacle term
# sets the speed (nowhere in the Fig-2 scene: its readings stay >= 0.39 m). It is also where eq 20's
# R/(R + d_i) widens the forcelets most (sigma 27 deg far away, 46 deg at d = 0.15 m).
# Four noise realisations (f_stoch rows 0..3, as fig7_nlad_approach.yaml); the analysis rebuilds f(phi) at
# every logged sample and reads eq 24 where the readings are smallest.
paper: attractor_dynamics
description: NLAD through a 0.7 m gap between two discs, where eq 24's obstacle term and eq 20's R/(R+d) act.
plant: {type: heading_robot}
obstacles:
  - name: upper
    shape: {type: circle, center: [0.0, 0.45], radius: 0.1}
  - name: lower
    shape: {type: circle, center: [0.0, -0.45], radius: 0.1}
controller:
  goal: [1.2, 0.0]
  goal_tolerance: 0.05
  terms:
    - {type: nlad_heading, name: heading, lambda_t: 1.0, beta1: 25.790339917193062, beta2: 0.2, periodic: images,
       sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    - {type: nlad_velocity, name: velocity, c1: 10.0, c2: 260.0, psi_dot_max: 0.5, v_max: 0.1, beta2: 0.2,
       sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}}
initial: {x: -1.8, y: 0.0, phi: 0.0, v: 0.0}
sim:
  t_final: 60.0              # arrives at ~32 s (measured)
  dt: 0.01
  record_dt: 0.1
  seed: 7
  stop_at_goal: true
  goal_speed_tolerance: 0.05
analysis:
  type: heading_attractors
  term: heading
  velocity_term: velocity
  n_grid: 512
  realisations: 4
  settle_time: 0.0
  angle_deg: 10.0
figures:
  - type: trajectories
    id: gap_nlad
    caption: "NLAD through a 0.7 m gap (target behind it): the closest readings (0.15 m) are below v_max/psi_dot_max = 0.2 m, where eq 24's obstacle term sets the speed."
    runs: {"NLAD (eqs 18-24)": attractor_dynamics/gap_nlad}
expect:
  - {kind: check, figure: gap_nlad, metric: closest_approach.max_min_reading, op: lt, value: 0.2,
     claim: "Eq 24's obstacle term binds: in every realisation the closest reading is below v_max/psi_dot_max = 0.2 m",
     note: "Property of the scene (chosen so); measured 0.150 m. Below 0.2 m, V_obs = psi_dot_max d_min < v_max."}
  - {kind: paper, figure: gap_nlad, metric: closest_approach.obstacle_dominance, op: gt, value: 0.0,
     quote: "with intensity c_1 and c_2, that are adjusted such that in the presence of strong obstacle contributions the obstacle, c_2, term dominates and in the absence of such contributions the target's term, c_1, dominates.",
     claim: "At the closest approach the obstacle term of eq 24 dominates: the speed is nearer V_obs than V_tar (every realisation)",
     note: "obstacle_dominance = |v - V_tar| - |v - V_obs| in the worst realisation; measured +0.023 m/s (v = 0.0759, V_obs = 0.0749, V_tar = 0.1). Without the obstacle term v = V_tar and it is -0.025."}
  - {kind: paper, figure: gap_nlad, metric: realisations_reached, op: eq, value: 4,
     quote: "The obvious advantage of this method is the asymptotical stability of the entire control scheme, making the system concomitantly robust against perturbations.",
     claim: "The NLAD robot passes the gap and reaches the target in all 4 noise realisations"}
  - {kind: paper, figure: gap_nlad, metric: realisations_min_clearance, op: gt, value: 0.25,
     quote: "For the navigation of a robot in the plane, and to the behaviours avoid obstacles and go to target",
     claim: "Through the gap the robot's rim stays more than 5 cm from both discs (centre clearance > R + 0.05 m), every realisation",
     note: "Strict: R = 0.2 m plus a stated 5 cm margin. The gap leaves at most 0.15 m per side; measured 0.350 m (centre)."}

# vector_potential, Example 2 (eq 20): a polar manipulator (only its gripper in the workspace) is driven by
# a joint-space PD to a target behind the rectangle 0.6 <= x <= 6, 0.8 <= y <= 1.2.
# Base file shared by the ex2_* configs (files starting with "_" are bases, not run on their own). The
# steering terms (PPC, LAC, clamp, damping) are listed in each figure's config; their `band` block and gains
# are the same in every file (tests/papers/test_vector_potential_ex2.py checks that they stay equal).
paper: vector_potential
plant:
  type: polar_arm
  mass: 1.0            # M = 1 kg; Coriolis 2 M r r' theta' (printed without r'), centrifugal -M r theta'^2
controller:
  # The target is NOT given in the paper. (1.5, -0.3) lies behind (below) the rectangle, 1.1 m under its
  # bottom face, outside the 0.3 m band (a target inside the band would be pushed away by the PPC); the
  # free joint-PD path from (2, 2) to it cuts through the rectangle (Fig 6, claimed in ex2_free). With the
  # PPC alone the gripper lands on the top face near x = 2 and the PD (r pulled toward r_d = 1.53, theta
  # toward theta_d = -11.3 deg) holds it there: a local equilibrium near x = 1.43 (Fig 7).
  # Everything the steering derives from the target (Gamma_T / Gamma_o, xi_r, xi_n, the clamp's extent,
  # the way round) is derived automatically from the target and the band's model of u_g (band.u_g, the
  # goal PD's kp and space) by pfnav/control/partition.py, so `--set controller.goal=[X, Y]` is the only
  # change needed for another target; ex2_targets_sweep.yaml measures how often each figure's behaviour
  # holds over 60 targets behind the rectangle.
  # Why this target for the figures (issue 19 item 2): it was picked, before any sweep, as the first point
  # tried that lies behind the rectangle, below the band, with a free path through the rectangle, left of
  # the middle so that Fig 8's detour round the left end is short. It is not a typical point of the sweeps,
  # and a single run's margins are not the controller's: over the 60 targets Fig 8's 2 cm clearance holds at
  # 34/60 (here 4.4 cm), Fig 9 keeps out at 34/60 (here it does), Fig 10's LAC acts >= 1 s at 1/60 (here
  # 0.5 s). Where a figure's statement is a property over targets the claims say so with rates
  # (ex2_targets_*.yaml) and the single-run claim is a finding when the rate does not carry it.
  goal: [1.5, -0.3]
  goal_tolerance: 0.01 # "reached": final |gripper - target| <= 1 cm
  terms:
    # u_g: tau = -kp (theta - theta_d) - kd theta', F = -kp (r - r_d) - kd r' (the paper prints + signs; it
    # means negative feedback), theta_d, r_d from the target by inverse kinematics.
    - {type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}
obstacles:
  - name: rect
    shape: {type: rectangle, xmin: 0.6, xmax: 6.0, ymin: 0.8, ymax: 1.2}
    motion: {type: static}
initial:
  theta: 0.7853981633974483   # 45 deg
  r: 2.8284271247461903       # sqrt(8): the gripper starts at (2, 2)
  theta_dot: 0.0
  r_dot: 0.0
sim:
  # The joint PD is slow (theta: r^2 theta'' + 3 theta' + 0.5 theta = ..., time constant ~5 s at r ~ 2.8,
  # an oscillation of period ~40 s at r ~ 5): 100 s covers the detour of Fig 8 for targets up to x ~ 5
  # (the shipped target is reached at ~29 s) and the settling of the trapped runs.
  t_final: 100.0
  dt: 0.02             # fixed-step RK4; dt = 0.01 gives the same metrics to 3 digits (checked when chosen)
  record_dt: 0.02      # every step: path_jitter is computed from the samples

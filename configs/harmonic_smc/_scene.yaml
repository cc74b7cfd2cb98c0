# harmonic_smc (Ferrara & Rubagotti, ICRA 2007 workshop), section VII: a dynamic unicycle (eqs 1-3) driven by
# sliding-mode control (eqs 10-13) along the anti-gradient of a time-varying harmonic dipole field (eq 18)
# whose security radii grow with the collision cone (eqs 14-17, 19-20); two moving obstacles blended by the
# algorithm of section VI. Base file shared by the harmonic_smc configs (files starting with "_" are bases).
#
# Given by the paper: start (-12, 2), phi = 0, vC = omega = 0, goal at the origin; a0 = 0.2 m/s^2,
# v0 = 1 m/s; tau_t~ = 2.5 N, tau_r~ = 10 N m, c = 1; h = 2, R = 1 m, Rbar = 20 m for both obstacles;
# m, J nominal 10 (bounds [9, 11]); N_t, N_r sinusoids of amplitude 0.5 N / 0.5 N m; obstacle 1 circles the
# goal 6 m from it, obstacle 2 starts at (-14, -4) and moves at 0.75 m/s.
# NOT given, chosen here (each with its reason, below): the disturbance frequencies, the obstacle sizes and
# the robot's footprint, obstacle 1's angular speed and start angle, obstacle 2's heading (both read off
# Fig 6's axes), the blending tolerance Delta_d-bar, the terminal mode (the printed law does not stop), the
# integration step. monte_carlo.yaml draws every one of the scene's free choices (and m, J) over a range.
paper: harmonic_smc
plant:
  type: unicycle_dynamic
  # m, J: the paper's nominal 10 kg, 10 kg m^2 for the figures; the bounds (4), m, J in [9, 11], are covered
  # by monte_carlo.yaml (m, J drawn uniformly in [9, 11]) and mass_inertia_sweep.yaml (the corners).
  mass: 10.0
  inertia: 10.0
  # Disturbances N(t) = 0.5 sin(w t + phase): w not given. w_t = 1 rad/s (period 6.3 s) and w_r = 2 rad/s
  # (3.1 s): slow compared with the sliding dynamics (c = 1 /s and the ~1 rad/s^2 turning authority), and
  # several periods within the run, so the robot meets every phase of both; monte_carlo.yaml draws
  # frequencies in [0.2, 5] rad/s and phases in [0, 2 pi).
  Nt_amplitude: 0.5
  Nt_frequency: 1.0
  Nr_amplitude: 0.5
  Nr_frequency: 2.0
initial: {x: -12.0, y: 2.0, phi: 0.0, vC: 0.0, omega: 0.0}
controller:
  goal: [0.0, 0.0]
  # "Reaches the goal": within 2 cm of it (the goal tolerance of `reached`).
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
      # Delta_d-bar of section VI: not given. 1 m: the blend must smooth over the changes of d_j that happen
      # within one response time of the heading loop (1/c = 1 s at v0 = 1 m/s: 1 m), so that the nearest
      # obstacle cannot flip back and forth faster than the robot can turn; and 1 m = R, the scale of a
      # security circle. The paper: Delta_d-bar = 0 "degenerates into" the hard switching it rejects.
      delta_d: 1.0
      # The paper's eq 26 (printed garbled) is the gradient of eq 18 through R~(r) = R + h/(r beta): kept
      # (radius_gradient: true), beta held fixed in the gradient as in the proof of Theorem 1.
      radius_gradient: true
      boundary_layer: 0.0     # the paper's sign() law (eqs 12-13), no boundary layer
      # Terminal mode (not in the paper; see pfnav/control/harmonic_smc.py): inside 0.5 m of the goal (a fifth
      # of the 2.5 m safe zone, eq 27) the reference becomes a braking one the robot can follow, a_T =
      # 0.1 m/s^2 < (tau_t~ - N_t+)/m+ = 2/11 = 0.18 m/s^2, heading along the line to the goal (reversing if
      # the goal is behind), heading held within 1 cm. The printed law (terminal: false) never stops:
      # printed_law_at_goal.yaml records it.
      terminal: true
      terminal_radius: 0.5
      terminal_accel: 0.1
      hold_radius: 0.01
obstacles:
  # Sizes: not given. Section IV: "the radius R of the security circle of the obstacle can be the sum of the
  # obstacle radius and the radius of a circle around the robot". With R = 1 m: the robot a disc of radius
  # 0.5 m (its footprint), obstacle 1 a disc of radius 0.5 m, obstacle 2 a 0.8 x 0.6 m rectangle (its
  # circumscribed radius 0.5 m). The footprint enters as obstacle growth (shape `grown`, by 0.5 m): the
  # simulator's distances, `collided` and `min_clearance` are then between the robot's disc and the obstacle.
  - name: obstacle1
    # Circles the goal at 6 m; angular speed and start angle not given. 0.1 rad/s counter-clockwise (0.6 m/s:
    # slower than the robot's v0 and obstacle 2's 0.75 m/s). Start angle 115 deg: Fig 6's distance axis
    # for obstacle 1 ends at 15 m, so the largest robot-obstacle 1 distance lies in (10, 15] m: the start
    # (-12, 2) is 10-15 m from the obstacle iff the start angle is 55-106 deg from the robot's bearing
    # (170.5 deg), i.e. 64.5-115.5 deg -- here 55.5 deg from it: 10.07 m. Of those, the largest start
    # angle: the obstacle then crosses the robot's straight path to the goal when a robot that ignored it
    # would be there (threat_no_field.yaml: that robot runs into it; at 108 deg it would miss by 0.09 m).
    shape: {type: grown, by: 0.5, shape: {type: circle, center: [-2.535709570444196, 5.4378467222199], radius: 0.5}}
    motion: {type: circular, pivot: [0.0, 0.0], angular_speed: 0.1, reference: [-2.535709570444196, 5.4378467222199]}
  - name: obstacle2
    # Starts centred at (-14, -4) at 0.75 m/s; heading not given. Fig 6's distance axis for obstacle 2 ends
    # at 30 m and Fig 6 runs to 40 s with the robot at the goal by then: the distance at 40 s, |(-14, -4) +
    # 30 u|, is the largest and lies in (20, 30] m iff the heading is in [-60, -19.5] or [51.3, 92] deg.
    # 60 deg: obstacle 2 crosses the robot's start line behind it and then runs up the left of obstacle 1's
    # orbit; its line passes 10.1 m from the goal (outside the safe zone, eq 27).
    shape: {type: grown, by: 0.5, shape: {type: rectangle, xmin: -14.4, xmax: -13.6, ymin: -4.3, ymax: -3.7}}
    motion: {type: linear, speed: 0.75, heading: 1.0471975511965976}  # 60 deg
sim:
  # Fig 4-8 run to 40 s; 50 s leaves the robot 10 s at rest at the goal.
  t_final: 50.0
  # dt: the sign() law switches at most once per step; with RK4 at 10 ms the chattering of vC is
  # ~ tau_t~/m dt = 2.5e-3 m/s and of s_r ~ tau_r~/J dt = 1e-2 rad/s, a fifth of the claims' bands. Checked
  # at 5 ms: arrival 18.30 s (10 ms: 18.25 s), clearance 1.594 m (1.598 m), the same claims pass.
  dt: 0.01
  record_dt: 0.05
  # The controller stops the robot (terminal mode): the simulator's stop rule is off, so every claim is
  # about the robot the controller leaves at rest.
  stop_at_goal: false

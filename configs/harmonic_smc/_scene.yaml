# harmonic_smc (Ferrara & Rubagotti, ICRA 2007 workshop), section VII: a dynamic unicycle (eqs 1-3) driven by
# sliding-mode control (eqs 10-13) along the anti-gradient of a time-varying harmonic dipole field (eq 18)
# whose security radii grow with the collision cone (eqs 14-17, 19-20); two moving obstacles blended by the
# algorithm of section VI. Base file shared by the harmonic_smc configs (files starting with "_" are bases).
#
# Given by the paper: start (-12, 2), phi = 0, vC = omega = 0, goal at the origin; a0 = 0.2 m/s^2,
# v0 = 1 m/s; tau_t~ = 2.5 N, tau_r~ = 10 N m, c = 1; h = 2, R = 1 m, Rbar = 20 m for both obstacles;
# m, J nominal 10 (bounds [9, 11]); N_t, N_r sinusoids of amplitude 0.5 N / 0.5 N m; obstacle 1 circles the
# goal 6 m from it, obstacle 2 starts at (-14, -4) and moves at 0.75 m/s.
# NOT given, chosen here (each with its reason, below): m and J of the simulated robot, the disturbance
# frequencies, the obstacle sizes, obstacle 1's angular speed and start angle, obstacle 2's heading, the
# blending tolerance Delta_d-bar, the integration step.
paper: harmonic_smc
plant:
  type: unicycle_dynamic
  # Robustness: the simulated robot is NOT the nominal one. m = 11 kg (upper bound m+) and J = 9 kg m^2
  # (lower bound J-); the controller knows neither (its gains are the paper's). Note: with m = 11 the
  # translational reaching condition is marginal: the torque bound gives |vC'| >= (tau_t~ - N_t+)/m+ =
  # 2/11 = 0.18 m/s^2 < a0 = 0.2 = |vd'| on the ramp and on the goal approach, so s_t lags there by a few
  # cm/s (measured: |s_t| <= 0.022 m/s after 1 s, largest on the ramp and the final approach);
  # tau_t~ >= m+ a0 + N_t+ = 2.7 N would remove it.
  mass: 11.0
  inertia: 9.0
  # Disturbances N(t) = 0.5 sin(w t): w not given. w_t = 1 rad/s (period 6.3 s) and w_r = 2 rad/s (3.1 s):
  # slow compared with the sliding dynamics (c = 1 /s and the ~1 rad/s^2 turning authority), and several
  # periods within the ~45 s run, so the robot meets every phase of both.
  Nt_amplitude: 0.5
  Nt_frequency: 1.0
  Nr_amplitude: 0.5
  Nr_frequency: 2.0
initial: {x: -12.0, y: 2.0, phi: 0.0, vC: 0.0, omega: 0.0}
controller:
  goal: [0.0, 0.0]
  # "Reaches the goal and stops": the run ends when the robot is within 2 cm of the goal with |vC| < 0.1 m/s
  # (vd = sqrt(2 a0 zeta) = 0.09 m/s at 2 cm: the reference itself goes to 0 at the goal).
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
      # Delta_d-bar: not given. 0 m = only the obstacle with the nearest security circle (eq 28). Chosen by
      # an exploratory scan (an earlier obstacle-1 start and obstacle-2 headings 10-30 deg, most of which
      # cross the safe zone): Delta_d-bar = 0 and 0.1 m had no collision at any of 7 headings, 1 m
      # collided at 17 deg, 2 m at 20 deg (blending two dipoles of comparable weight can lead between the
      # two obstacles). The chattering that the paper fears from hard switching did not show up: the
      # radii change slowly compared with the heading loop.
      delta_d: 0.0
      # The paper's eq 26 (printed garbled) is the gradient of eq 18 through R~(r) = R + h/(r beta): kept
      # (radius_gradient: true), beta held fixed in the gradient as in the proof of Theorem 1.
      radius_gradient: true
      boundary_layer: 0.0     # the paper's sign() law (eqs 12-13), no boundary layer
obstacles:
  # Sizes: not given. The security radius R = 1 m is "the obstacle radius plus the radius of a circle
  # around the robot" (section IV): obstacle 1 a disc of radius 0.5 m, obstacle 2 a 1.0 x 0.6 m rectangle
  # (half-diagonal 0.58 m), leaving a robot radius of 0.4-0.5 m inside R. The robot is the point (x, y)
  # in the simulation; the no-collision claims ask for a 0.3 m margin to the obstacle boundary.
  - name: obstacle1
    # Circles the goal at 6 m. Angular speed 0.1 rad/s counter-clockwise (0.6 m/s, slower than the robot's
    # v0 and obstacle 2), start angle 118 deg: it then crosses the robot's straight path to the goal
    # (at 170.5 deg) just when a robot that ignored it would be there; threat_no_field.yaml shows that
    # robot colliding.
    shape: {type: circle, center: [-2.8168293767153454, 5.297685557153561], radius: 0.5}
    motion: {type: circular, pivot: [0.0, 0.0], angular_speed: 0.1, reference: [-2.8168293767153454, 5.297685557153561]}
  - name: obstacle2
    # Starts centred at (-14, -4); heading not given: 35 deg above +x, (0.6144, 0.4302) m/s. Its line then
    # passes 4.8 m from the goal, outside the safe zone (eq 27, 2.5 m; the paper assumes obstacles never
    # enter it): headings between 4 and 28 deg cross the safe zone (at 20 deg the obstacle passes 1.03 m
    # from the goal and the robot is chased around it for 45 s). Slower than the robot and starting behind
    # it, obstacle 2 cannot catch a robot on the direct path (threat_no_field.yaml); it comes into play
    # through the detour around obstacle 1, which leads the robot toward it (the field of section VI picks
    # obstacle 2 for part of the run and its radius grows). heading_sweep.yaml runs other headings.
    shape: {type: rectangle, xmin: -14.5, xmax: -13.5, ymin: -4.3, ymax: -3.7}
    motion: {type: linear, velocity_xy: [0.6143640332167438, 0.43018232726328454]}
sim:
  t_final: 80.0
  # dt: the sign() law switches at most once per step; with RK4 at 5 ms the chattering of vC is
  # ~ tau_t~/m dt = 1e-3 m/s and of s_r ~ tau_r~/J dt = 6e-3 rad/s. Checked at 2.5 ms: every claim holds,
  # the scenario's clearances 1.654 / 0.516 m (5 ms: 1.654 / 0.542 m), arrival 34.9 s (35.4 s); 5 ms keeps
  # the paper check near 30 s.
  dt: 0.005
  record_dt: 0.05
  stop_at_goal: true
  goal_speed_tolerance: 0.1

# Section VII / Figs 4-8: the full method (collision-cone radii, section VI blending, SMC) in the scene of
# _scene.yaml. The analysis logs what the law computed at every logged sample into reference.csv.
extends: _scene.yaml
description: "Dynamic unicycle, SMC along a collision-cone harmonic field: two moving obstacles, Figs 4-8."
analysis:
  type: smc_reference
  term: smc
  # Sliding variables "steered to zero": measured after a 1 s reaching phase, in the bands eps_t = 0.05 m/s
  # and eps_r = 0.05 rad/s (ten times the sign law's chattering at dt = 5 ms). s_r jumps where the field
  # switches (the paper says so of sr): the claim is that it returns within the reaching-time bound after
  # each switching event, and stays in the band otherwise.
  settle_time: 1.0
  eps_t: 0.05
  eps_r: 0.05
  # The sliding metrics cover the paper's law: from settle_time to the terminal mode. The "final" window:
  # its last 5 s.
  final_window: 5.0
  final_exclude: 0.0
figures:
  - type: smc_trajectory
    id: fig4
    caption: "Fig. 4. The mobile robot trajectory in the plane: the robot is represented as a triangle, while the two obstacles are represented as a circle and a rectangle, respectively"
    extent: [-15.0, 10.0, -10.0, 10.0]
  - type: table_panels
    id: fig5
    caption: "Fig. 5. The three velocity profiles: the minimum of them (solid line) is the actual reference signal"
    panels:
      - title: Velocity references
        ylabel: v [m/s]
        ylim: [-0.5, 8.0]     # vd < 0 in the terminal mode where the goal is behind (by the sign-law chatter)
        curves:
          - {column: v_ramp, label: "$a_0 t$", style: "--", width: 1.0}
          - {column: v_approach, label: "$\\sqrt{2 a_0 \\zeta}$", style: "-.", width: 1.0}
          - {column: v_cruise, label: "$v_0$", style: ":", width: 1.2}
          - {column: vd, label: "$v_d$", style: "k-", width: 2.0}
  - type: table_panels
    id: fig6
    caption: "Fig. 6. Time evolution of the two distances, delta1(1) and delta1(2), between the mobile robot and the obstacles"
    panels:
      - title: Distance from the first obstacle
        ylabel: "$\\delta_1(1)$ [m]"
        hlines: {"R = 1 m": 1.0}
        curves:
          - {column: r_obstacle1, label: "$\\delta_1(1)$ (centre)"}
          - {column: clearance_obstacle1, label: "to the disc's boundary", style: "--", width: 1.0}
      - title: Distance from the second obstacle
        ylabel: "$\\delta_1(2)$ [m]"
        hlines: {"R = 1 m": 1.0}
        curves:
          - {column: r_obstacle2, label: "$\\delta_1(2)$ (centre)"}
          - {column: clearance_obstacle2, label: "to the rectangle's boundary", style: "--", width: 1.0}
  - type: table_panels
    id: fig7
    caption: "Fig. 7. Time evolution of the two time-varying security radii, R1 and R2, of the obstacles"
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
  - type: table_panels
    id: fig8
    caption: "Fig. 8. Time evolution of st(t) and sr(t), respectively"
    panels:
      - title: Sliding manifold s_t
        ylabel: "$s_t$ [m/s]"
        curves: [{column: s_t, label: "$s_t$", width: 0.8}]
      - title: Sliding manifold s_r
        ylabel: "$s_r$ [rad/s] (symlog)"
        # Unclipped, on a symmetric-log axis (linear within +-0.05 rad/s, the band of the claims, shaded): the
        # jumps of s_r where the field switches show at full height.
        yscale: symlog
        linthresh: 0.05
        curves: [{column: s_r, label: "$s_r$", width: 0.8}]
  - type: run_animation
    id: fig4_animation
    caption: "Not a paper figure: Fig 4 as an animation, figures/fig4_animation.gif (the robot a triangle, the obstacles moving, their security circles R~ growing and shrinking); also `pfnav animate results/harmonic_smc/scenario`."
expect:
  # Every number below is measured from this run's timeseries.csv / reference.csv (metrics.json). The
  # simulator's stop rule is off (_scene.yaml): the run goes on to 50 s whatever the robot does.
  - {kind: paper, metric: reached, op: eq, value: true, figure: fig4,
     quote: "As it is apparent, the robot correctly avoids the obstacles and reaches the goal point.",
     claim: "Fig 4: the robot is within 2 cm of the goal at the end of the run (50 s, no stop rule)"}
  - {kind: paper, metric: arrival.arrival_time, op: le, value: 40.0, figure: fig4,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     claim: "it reaches the goal (within 2 cm, for good) within the 40 s that Figs 5-8 plot"}
  - {kind: paper, metric: arrival.final_speed, op: le, value: 0.01, figure: fig5,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     note: "The stop is the terminal mode's (pfnav/control/harmonic_smc.py), not the printed law's: printed_law_at_goal.yaml records that the printed law does not stop. 0.01 m/s: ten times the sign law's chattering tau_t~/m dt = 1e-3 m/s.",
     claim: "... and then it stops: |vC| <= 0.01 m/s at 50 s, the robot left at the goal by the controller"}
  - {kind: paper, metric: arrival.final_turn_rate, op: le, value: 0.05, figure: fig5,
     quote: "In spite of this, the mobile robot reaches the goal point in finite time and then it stops.",
     note: "0.05 rad/s: ten times the sign law's chattering tau_r~/J dt = 5e-3 rad/s.",
     claim: "... and does not turn on the spot: |omega| <= 0.05 rad/s at 50 s"}
  # Section VI's blend exists to stop "a chattering-like behavior" of the trajectory when the nearest
  # obstacle switches often. Measured as the path's total turning (heading_variation, the sum of |heading
  # change| between samples): a path that skirts both obstacles and returns to its course turns less than
  # one full turn in all. This scene never brings d1 and d2 close for long, so it cannot tell the blend
  # from hard switching: at 10 ms 4.51 rad with the blend, 4.45 rad with Delta_d-bar = 0 (no_blend; the
  # 10.7 rad once quoted here was a 20 ms run). blend_gap.yaml is the scene that exercises the blend.
  - {kind: paper, metric: heading_variation, op: le, value: 6.283185307179586, figure: fig4,
     quote: "if in a time interval the values of d for different obstacles are very close to each other, the switchings could be too frequent, and this could make the trajectory of the robot present a chattering-like behavior.",
     note: "The blend of section VI is the paper's remedy; the claim is that the blended field's path has no chattering: its total turning is below one full turn (2 pi rad).",
     claim: "no chattering-like path: the robot's total turning over the run <= 2 pi rad"}
  - {kind: paper, metric: collided, op: eq, value: false, figure: fig6,
     quote: "As it is apparent, the robot correctly avoids the obstacles and reaches the goal point.",
     claim: "Figs 4, 6: the robot's disc (radius 0.5 m) never touches either obstacle"}
  # Fig 6's axes (15 m, 30 m) justify the scene's start angle and heading (_scene.yaml); the measured
  # largest distances are in metrics.json (centre_max_distance: 10.07 m and 28.9 m), not claimed, so that a
  # change of the scene is judged by the paper's statements alone.
  # Fig 7: R~ grows exactly while the obstacle closes in (eqs 19-20). Judged against the approach measured
  # from the logged centre distances (dr/dt by central differences, |dr/dt| >= 0.1 m/s), not the law's
  # own V_r: a reversed collision-cone test fails it. (That R1 rises above R at all is the scene's doing:
  # obstacle 1 comes toward the robot; kept as a check.)
  - {kind: check, metric: collision_cone.obstacle1.fraction_agree, op: eq, value: 1.0, figure: fig7,
     note: "Eqs 19-20 by construction, against an independent measure of the approach: fails if the cone test is reversed.",
     claim: "Fig 7: R1 is raised exactly at the samples where obstacle 1 and the robot approach each other (dr/dt < 0)"}
  - {kind: check, metric: collision_cone.obstacle2.fraction_agree, op: eq, value: 1.0, figure: fig7,
     note: "As above, obstacle 2.",
     claim: "Fig 7: R2 is raised exactly where obstacle 2 and the robot approach each other"}
  - {kind: check, metric: security_radius_max.obstacle1, op: gt, value: 1.0, figure: fig7,
     note: "The scene's obstacle 1 comes toward the robot, so eq 19 raises its radius: a property of the chosen scene.",
     claim: "Fig 7: the collision cone raises obstacle 1's radius above R = 1 m (it threatens the robot)"}
  # Gain dominance (eqs 8, 12): the speed loop holds s_t = 0 on the ramp vd' = a0 only if (tau_t~ - N_t+)/m
  # > a0. At the configured m = 10 kg: (2.5 - 0.5)/10 = 0.2 = a0, margin 0 (the condition holds with no
  # margin); at the bound m+ = 11 kg it fails (finding below).
  - {kind: check, metric: gain_dominance.margin, op: ge, value: 0.0, figure: fig5,
     note: "(tau_t~ - N_t+)/m - a0 at the configured m = 10 kg: 0, i.e. the paper's gain just dominates the ramp.",
     claim: "the traction gain dominates the ramp at the configured m: (tau_t~ - N_t+)/m >= a0"}
  - kind: finding
    metric: gain_dominance.worst_case_margin
    op: lt
    value: 0.0
    figure: fig5
    quote: "then the two sliding manifolds are reached in finite time, provided that the amplitudes tau_t~ and tau_r~ are large enough."
    note: "At the paper's own bounds (4)-(5), m+ = 11 kg, N_t+ = 0.5 N: (2.5 - 0.5)/11 = 0.182 m/s^2 < a0 = 0.2 (margin -0.018): the paper's tau_t~ = 2.5 N is not 'large enough' for its ramp at m > 10 kg; s_t then grows during the start ramp (monte_carlo.yaml draws m in [9, 11])."
    claim: "tau_t~ does NOT dominate vd' = a0 over the paper's mass bounds (worst case at m+ = 11 kg)"
  - {kind: check, metric: security_radius_min.obstacle1, op: ge, value: 1.0, figure: fig7,
     note: "Eqs 19-20 clip R~ to [R, Rbar]: true by construction, kept as a guard on the logging.",
     claim: "Fig 7: R1 >= R = 1 m"}
  - {kind: check, metric: security_radius_max.obstacle2, op: le, value: 20.0, figure: fig7,
     note: "Eqs 19-20 clip R~ to [R, Rbar]: true by construction.",
     claim: "Fig 7: R2 <= Rbar = 20 m"}
  # From the logged vd and zeta: after the ramp, vd < v0 only inside zeta < 2.5 m, and vd = v0 only outside;
  # both edges within one sample (0.05 s at 1 m/s = 0.05 m) of 2.5 m.
  - {kind: check, metric: safe_zone.zeta_max_below_cruise, op: approx, value: 2.5, abs: 0.06, figure: fig5,
     note: "Eq 27 is arithmetic on eq 8 (v0^2/(2 a0) = 2.5 m); this checks that the logged vd is eq 8's.",
     claim: "Fig 5: vd drops below v0 as soon as zeta < 2.5 m (within one 0.05 m sample) and only there"}
  - {kind: check, metric: safe_zone.zeta_min_at_cruise, op: approx, value: 2.5, abs: 0.06, figure: fig5,
     note: "As above: eq 8 in the log.",
     claim: "Fig 5: vd = v0 everywhere outside the safe zone down to zeta = 2.5 m (within one sample)"}
  - {kind: check, metric: obstacle_goal_min_distance.obstacle2, op: ge, value: 2.5,
     note: "Section V assumes no obstacle enters the safe zone; obstacle 2's heading is chosen so (obstacle 1's 6 m orbit cannot enter it, so it is not claimed).",
     claim: "section V assumption: obstacle 2's centre never enters the safe zone"}
  # Fig 8, judged on the paper's law (before the terminal mode, from 16.4 s here).
  - {kind: paper, metric: sliding.s_t_fraction_within, op: ge, value: 0.95, figure: fig8,
     quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller.",
     claim: "Fig 8: s_t is steered to zero: |s_t| <= 0.05 m/s for >= 95 % of the time after 1 s"}
  - {kind: paper, metric: sliding.s_t_max_abs, op: le, value: 0.1, figure: fig8,
     quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller.",
     claim: "Fig 8: |s_t| <= 0.1 m/s (the figure's axis) after 1 s"}
  # s_r after switching events (the nearest obstacle changes, an obstacle enters or leaves the blend, a
  # radius branch changes: V_r changes sign, R~ saturates). The reaching-time bound from eqs 3-5, 11-13:
  # J+ |s_r(t_e+)| / (tau_r~ - N_r+), J+ = 11, N_r+ = 0.5, two samples of slack (smc_reference.py).
  - {kind: paper, metric: sliding.reaching_unreturned, op: eq, value: 0, figure: fig8,
     quote: "The sliding variable sr tends to diverge instantaneously, but, as soon as the considered time instant has passed, the control variable tau_r is again capable of steering sr to zero.",
     claim: "Fig 8: after every switching event s_r comes back to |s_r| <= 0.05 rad/s (before the terminal mode)"}
  - kind: finding
    metric: sliding.reaching_late
    op: ge
    value: 1
    figure: fig8
    quote: "The sliding variable sr tends to diverge instantaneously, but, as soon as the considered time instant has passed, the control variable tau_r is again capable of steering sr to zero."
    note: "Not within the reaching-time bound after every event: 2 of 6 event groups come back late. In the encounter of 3.7-6.1 s (both obstacles near, 11 switching events in 2.4 s: the nearest obstacle flips, obstacle 2 enters and leaves the blend, R1 saturates) each event kicks s_r again before it is back, |s_r| climbs to 3.3 rad/s and returns after 2.45 s against a bound of 0.37 s for the first jump. The bound assumes the reference terms c phi_e' - phi_d'' negligible next to the torque; there they are not."
    claim: "s_r is NOT back within the reaching-time bound after every switching event (>= 1 late)"
  - kind: finding
    metric: sliding.between_events_max_abs
    op: ge
    value: 0.5
    figure: fig8
    quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller."
    note: "Outside the reaching windows of the switching events s_r still leaves its band: from 6.25 to 8.05 s, skirting obstacle 1 inside its grown circle, it reaches 1.3 rad/s without a switching event (phi_d turns faster than tau_r~/J lets the heading follow). Threshold: 10 x the band eps_r, an excursion of the order of the turning authority, not the band's edge. Over the whole law phase the median |s_r| is 0.004 rad/s (claimed below); the paper's own Fig 8 plots s_r on a -40..20 axis."
    claim: "s_r is NOT held in its band between switching events: it leaves it by >= 10 x eps_r = 0.5 rad/s"
  # s_r over the run as a distribution (replacing a max over the final 5 s, which depends on what the scene
  # does then): the median |s_r| over the paper's law phase is inside the band.
  - {kind: paper, metric: sliding.s_r_median_abs, op: le, value: 0.05, figure: fig8,
     quote: "Fig. 8 represents the sliding manifolds relative to the translational and the rotational component, respectively, which are both efficiently steered to zero by the controller.",
     claim: "Fig 8: s_r is steered to zero: the median |s_r| after 1 s (before the terminal mode) <= 0.05 rad/s"}

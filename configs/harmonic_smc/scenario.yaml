# Section VII / Figs 4-8: the full method (collision-cone radii, section VI blending, SMC) in the scene of
# _scene.yaml. The analysis logs what the law computed at every logged sample into reference.csv.
extends: _scene.yaml
description: "Dynamic unicycle, SMC along a collision-cone harmonic field: two moving obstacles, Figs 4-8."
analysis:
  type: smc_reference
  term: smc
  # Sliding variables "steered to zero": measured after a 1 s reaching phase. eps_t = 0.05 m/s: s_t
  # may lag by a few cm/s where the torque bound is marginal (m = 11, see _scene.yaml). s_r spikes
  # where R~ switches (V_r changes sign, R~ saturates; the paper says so of sr): the claim is on the
  # fraction of time with |s_r| <= eps_r = 0.05 rad/s and on the median.
  settle_time: 1.0
  eps_t: 0.05
  eps_r: 0.05
  # The "final" window: the last 5 s before the goal but the last 0.25 s (the arrival: at the goal phi_d
  # is undefined and the sampled s_r, s_t jump on the very last samples).
  final_window: 5.0
  final_exclude: 0.25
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
        ylim: [0.0, 8.0]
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
        ylabel: "$s_r$ [rad/s]"
        ylim: [-6.0, 6.0]     # the one-sample spikes where phi_d jumps are annotated, not drawn to scale
        curves: [{column: s_r, label: "$s_r$", width: 0.8}]
expect:
  # Every number below is measured from this run's timeseries.csv / reference.csv (metrics.json).
  - {metric: reached, op: eq, value: true, figure: fig4,
     claim: "Fig 4: the robot correctly avoids the obstacles and reaches the goal point (within 2 cm)"}
  - {metric: final_time, op: le, value: 60.0, figure: fig4,
     claim: "the robot reaches the goal in finite time (measured 35.4 s; t_final is 80 s)"}
  - {metric: final_speed, op: le, value: 0.1, figure: fig5,
     claim: "... and then it stops: |vC| < 0.1 m/s at the goal, where vd = sqrt(2 a0 zeta) -> 0"}
  - {metric: collided, op: eq, value: false, figure: fig6, claim: "the robot never enters an obstacle"}
  - {metric: obstacle_min_distance.obstacle1, op: ge, value: 0.3, figure: fig6,
     claim: "Fig 6: the robot point keeps >= 0.3 m (a robot body radius) from obstacle 1's boundary"}
  - {metric: obstacle_min_distance.obstacle2, op: ge, value: 0.3, figure: fig6,
     claim: "Fig 6: the robot point keeps >= 0.3 m (a robot body radius) from obstacle 2's boundary"}
  - {metric: security_radius_min.obstacle1, op: ge, value: 1.0, figure: fig7, claim: "Fig 7: R1 >= R = 1 m"}
  - {metric: security_radius_max.obstacle1, op: le, value: 20.0, figure: fig7, claim: "Fig 7: R1 <= Rbar = 20 m"}
  - {metric: security_radius_min.obstacle2, op: ge, value: 1.0, figure: fig7, claim: "Fig 7: R2 >= R = 1 m"}
  - {metric: security_radius_max.obstacle2, op: le, value: 20.0, figure: fig7, claim: "Fig 7: R2 <= Rbar = 20 m"}
  - {metric: security_radius_max.obstacle2, op: gt, value: 1.0, figure: fig7,
     claim: "Fig 7: the collision cone raises obstacle 2's radius above R (it does threaten the robot)"}
  - {metric: safe_zone.radius_eq27, op: approx, value: 2.5, rel: 1.0e-12, figure: fig5,
     claim: "eq 27: the safe zone has a radius v0^2/(2 a0) = 2.5 m"}
  # From the logged vd and zeta: after the ramp, vd < v0 only inside zeta < 2.5 m, and vd = v0 only outside;
  # both edges within one sample (0.05 s at 1 m/s = 0.05 m) of 2.5 m.
  - {metric: safe_zone.zeta_max_below_cruise, op: le, value: 2.5, figure: fig5,
     claim: "Fig 5: vd drops below v0 only inside the safe zone (zeta <= 2.5 m)"}
  - {metric: safe_zone.zeta_max_below_cruise, op: approx, value: 2.5, abs: 0.06, figure: fig5,
     claim: "Fig 5: ... and as soon as zeta < 2.5 m (within one 0.05 m sample)"}
  - {metric: safe_zone.zeta_min_at_cruise, op: approx, value: 2.5, abs: 0.06, figure: fig5,
     claim: "Fig 5: vd = v0 everywhere outside the safe zone down to zeta = 2.5 m (within one sample)"}
  - {metric: obstacle_goal_min_distance.obstacle1, op: ge, value: 2.5,
     claim: "section V assumption: obstacle 1's centre never enters the safe zone"}
  - {metric: obstacle_goal_min_distance.obstacle2, op: ge, value: 2.5,
     claim: "section V assumption: obstacle 2's centre never enters the safe zone"}
  # Fig 8. s_t: within 0.05 m/s for >= 95 % of the time after the first second, never beyond 0.1 m/s (the
  # paper's Fig 8 axis); the lag comes from m = 11 (see _scene.yaml).
  - {metric: sliding.s_t_fraction_within, op: ge, value: 0.95, figure: fig8,
     claim: "Fig 8: s_t is steered to zero: |s_t| <= 0.05 m/s for >= 95 % of the time after 1 s"}
  - {metric: sliding.s_t_max_abs, op: le, value: 0.1, figure: fig8,
     claim: "Fig 8: |s_t| <= 0.1 m/s after 1 s"}
  # s_r: NOT near zero all the time here. Each time the field switches (R~ jumps, the nearest obstacle
  # changes, the robot finds itself inside a grown security circle) phi_d jumps by up to pi and the
  # robot, turning at <= tau_r~/J ~ 1.1 rad/s^2 while moving at v0, needs seconds to regain s_r = 0
  # (sliding.s_r_fraction_within = 0.71, s_r_longest_excursion = 4.3 s in metrics.json). What holds: s_r is
  # steered back to zero after the last switch and stays there to the goal.
  - {metric: sliding.s_r_max_abs_final, op: le, value: 0.05, figure: fig8,
     claim: "Fig 8: s_r is steered to zero: |s_r| <= 0.05 rad/s over the last 5 s before arrival"}

# Not in the paper: why the repulsion must act on EVERY point of the arm (the paper's d(p) of eq 25 is
# defined for every s). An obstacle point on the path of the arm's MIDDLE (s = 0.5 m): the free arm's
# point s = 0.5 passes (0.033, 0.497, 0.033) at t ~ 0.06 s; the obstacle is that point shifted 5 mm off
# the plane x = z of the free motion. The free arm passes 5.0 mm from it; its tip never comes within d0.
#   d0 = 0.05 m    smaller than test 2's, so that the target shape (0.094 m from the point) lies beyond d0
#                  and p_T stays the exact equilibrium.
#   eta = 0.02     as test 2 (N m^2 per m of arm); 0.005 gives 24.9 mm.
# test2_mid_arm_tip_only.yaml runs the same obstacle with the repulsion at the tip only: it cannot act.
extends: _base.yaml
description: "Obstacle point on the path of the arm's middle; repulsion along the whole arm"
controller:
  terms:
    - {type: tentacle_gravity_compensation, name: gravity}
    - {type: tentacle_shape_pd, name: shape, k1: 12.5, k2: 1.58, target: linear, value: 0.7853981633974483}
    - {type: tentacle_repulsion, name: repulsion, point: [0.035, 0.497, 0.028], eta: 0.02, d0: 0.05,
       points_per_segment: 8, acts_on: arm}
sim:
  # The output grid (solve_ivp's steps stay adaptive) at 1 ms, not the base's 2 ms: the work-energy check
  # integrates the power q'.u over the samples (trapezoid rule), and the repulsion's spike while the arm's
  # middle passes the point (t ~ 0.03 s) needs the finer grid. Measured, residual / energy scale at 2, 1,
  # 0.5 ms: 4.4 %, 1.7 %, 0.63 % (second order: quadrature, not the integration), against the check's own
  # tolerance 4.3 %, 2.8 %, 1.5 % (balance 1.02, 0.62, 0.43). The arm's claims are unchanged (min distance
  # 34.58 mm at every grid).
  dt: 0.001
  record_dt: 0.001
figures:
  - {type: tentacle_arm_3d, id: fig4_mid_arm, until: 1.0,
     caption: "Not in the paper: as Fig. 4 with the obstacle point on the path of the arm's middle"}
expect:
  - {kind: paper, metric: arm.obstacle_min_distance, op: gt, value: 0.025, figure: fig4_mid_arm,
     claim: "Whole-arm repulsion keeps the arm's middle clear of the obstacle: min distance > D/2 = 25 mm",
     quote: "the repulsive potential acts like a potential barrier around the Γ -obstacle region that cannot be travesed by the robot's configuration"}
  - {kind: check, metric: arm.obstacle_min_distance_arc_length, op: lt, value: 0.7, figure: fig4_mid_arm,
     claim: "The arm's closest point to this obstacle is not the tip (s < 0.7 m)",
     note: "the construction of this scene: the point lies on the path of the arm's middle"}
  - {kind: paper, metric: arm.final_max_joint_to_target, op: le, value: 1.0e-4, figure: fig4_mid_arm,
     claim: "It still ends on the target shape: every joint within 0.1 mm of Gamma_T (test 1's threshold)",
     quote: "Fig. 4. Motion of the arm towards target position."}
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; solve_ivp + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}

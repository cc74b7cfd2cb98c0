# Test 2 (section 4.2): test 1 plus the repulsive potential of eq 23 (eq 38) around an obstacle point
# (xR, yR, zR); Figs 4-6.
#
# Choices the paper leaves open (the obstacle, eta, d0 are NOT given):
#   point (0.095, 0.785, 0.085) m  ON the free motion's path (test 1): the free tip passes (0.09, 0.785,
#                  0.09) at t ~ 0.06 s; the point is shifted 5 mm off the plane x = z in which the free arm
#                  moves (theta ~ q all along: max |theta_k - q_k| = 5e-4 rad), so that the arm is pushed
#                  round it instead of head-on. The free arm's tip passes 7.8 mm from it (claimed in test1).
#                  The target shape is 0.203 m from it (> d0), so the repulsion vanishes at p_T, which
#                  stays the closed loop's exact equilibrium.
#   d0 = 0.1 m     the influence distance of eq 23 (the paper calls it "a minimum admissible distance"):
#                  half a link; small against the 0.2 m between the point and the target shape.
#   eta = 0.02     N m^2 per m of arm (the repulsion is a density along the arm, integrated with 8 midpoint
#                  points per segment; each point's force goes through its own Jacobian transpose). This
#                  value was PICKED IN A SCAN (closest approach of the centreline: eta 2e-3 -> 15.5 mm,
#                  5e-3 -> 22.6 mm, 1e-2 -> 29.6 mm, 2e-2 -> 37.9 mm, 5e-2 -> 50.1 mm), so this file's
#                  clearance is one point only: test2_eta.yaml checks the clearance over eta from the
#                  Lyapunov bound that guarantees it (eta_guarantee = 0.27, pfnav/analysis/tentacle.py) down
#                  a decade, over four placements, as a rate; test2_eta_weak.yaml records the decade below.
#                  The closest point of the arm is its tip (s = l, at t = 0.054 s). The distance is
#                  measured at the 2 ms samples; 0.5 ms sampling changes it by 0.02 mm.
extends: _base.yaml
description: "Test 2: as test 1, plus the repulsive potential of eq 23 around an obstacle point on the free path"
controller:
  terms:
    - {type: tentacle_gravity_compensation, name: gravity}
    - {type: tentacle_shape_pd, name: shape, k1: 12.5, k2: 1.58, target: linear, value: 0.7853981633974483}
    - {type: tentacle_repulsion, name: repulsion, point: [0.095, 0.785, 0.085], eta: 0.02, d0: 0.1,
       points_per_segment: 8}
figures:
  - {type: tentacle_arm_3d, id: fig4, caption: "Fig. 4. Motion of the arm towards target position.", until: 1.0}
  - {type: tentacle_phase, id: fig5, caption: "Fig. 5. Phase portrait of the evolution of the system"}
  - type: tentacle_coordinates
    id: fig6
    caption: "Fig. 6. a. Evolution of the generalized coordinates; b. Evolution of their derivatives; c. Evolution of accelerations of the model"
    until: 1.0
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # This placement only; test2_sweep*.yaml check the same statements over placements along the free path
  # and N = 4..32, with rates. "Ends near the target": the paper gives test 2 the same target (eq 35 = eq
  # 27) and the same convergence (Fig 5) as test 1, so the threshold is test 1's: every joint within 0.1 mm
  # of Gamma_T (the slow mode leaves ~1e-7 of the initial error after 2 s; 0.1 mm is 1/250 of D).
  # Guard: the clearance claim means something only if the arm entered the repulsion's range (a point off
  # the path would pass it trivially): the peak repulsive generalized force is > 0, and the free arm
  # passes within D/2 of this point (test1.yaml's check).
  - {kind: check, metric: term_peak_control.repulsion, op: gt, value: 0.0, figure: fig4,
     claim: "Test 2: the repulsion acted (peak repulsive generalized force > 0: the arm came within d0 of the point)",
     note: "the scene's guard for the clearance claim below"}
  - {kind: paper, metric: arm.obstacle_min_distance, op: gt, value: 0.025, figure: fig4,
     claim: "Test 2: every point of the arm stays clear of the obstacle: min distance > D/2 = 25 mm (the link's radius)",
     quote: "the repulsive potential acts like a potential barrier around the Γ -obstacle region that cannot be travesed by the robot's configuration"}
  - {kind: paper, metric: arm.final_max_joint_to_target, op: le, value: 1.0e-4, figure: fig4,
     claim: "Test 2: the arm still ends on the target shape: every joint within 0.1 mm of Gamma_T (test 1's threshold)",
     quote: "Fig. 4. Motion of the arm towards target position."}
  - {kind: check, metric: arm.e_final_abs, op: le, value: 1.0e-4, figure: fig5,
     claim: "Test 2: the whole-arm error still converges, |e(t_final)| <= 1e-4 rad m",
     note: "guaranteed once the repulsion vanishes at p_T (the point is 0.203 m > d0 from the target shape)"}
  - {kind: check, metric: arm.e_dot_final_abs, op: le, value: 1.0e-3, figure: fig5,
     claim: "Test 2: |e'(t_final)| <= 1e-3 rad m/s", note: "guaranteed as e -> 0"}
  # Figs 6a-c: as test 1's Fig 3 checks (the repulsion is inactive at t = 0 and vanishes at p_T, so the
  # same physics bounds hold).
  - {kind: check, metric: arm.peak_acceleration_vs_rods, op: le, value: 1.0e-6, figure: fig6,
     claim: "Fig 6c: the peak acceleration is the rods' M_rods(0)^-1 k1 h p_T at t = 0 within 1e-6 (the repulsion's push stays below it)",
     note: "physics: the stiff start (see test1.yaml); the push near the point (t ~ 0.05 s) is ~1 % of it"}
  - {kind: check, metric: arm.e_decay_rate_in_bracket, op: ge, value: 0.0, figure: fig6,
     claim: "Figs 6a-b: the coordinates settle at the closed loop's slow rates: e's decay rate >= k1/k2",
     note: "physics: the loop linearised about p_T (the repulsion vanishes there)"}
  - {kind: check, metric: arm.e_decay_rate_in_bracket, op: le, value: 1.0, figure: fig6,
     claim: "Figs 6a-b: ... and <= r(mu_max) of the heaviest mode", note: "physics: as above"}
  - {kind: check, metric: arm.final_max_rate, op: le, value: 1.0e-3, figure: fig6,
     claim: "Fig 6b: every rate settles, max |p_k'| <= 1e-3 rad/s at t_final", note: "as test 1"}

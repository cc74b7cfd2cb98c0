# Test 2's sweep (test2_sweep.yaml), the placements on the free path WITHIN d0 = 0.1 m of the target
# shape: there the repulsion does not vanish at p_T, so p_T is no longer the closed loop's equilibrium and
# the arm settles where the PD's pull balances the repulsion. Points (free arm at t, shifted 5 mm off x = z):
#   tip,   t = 0.2 s: (0.1859, 0.737, 0.1974) -> (0.1909, 0.737, 0.1924)
#   tip,   t = 0.4 s: (0.2149, 0.7108, 0.2351) -> (0.2199, 0.7108, 0.2301)  (14 mm from the target tip)
#   s = 0.6 m, t = 0.1 s: (0.074, 0.5877, 0.0749) -> (0.079, 0.5877, 0.0699)
#   s = 0.4 m, t = 0.06 s: (0.0195, 0.3987, 0.0195) -> (0.0245, 0.3987, 0.0145)  (early, mid-arm)
extends: test2_sweep.yaml
description: "Test 2 with obstacle placements within d0 of the target shape x N = 4, 8, 16, 32"
sweep:
  grid:
    plant.segments: [4, 8, 16, 32]
  zip:  # the obstacle point's coordinates, in lock-step
    controller.terms[2].point[0]: [0.1909, 0.2199, 0.079, 0.0245]
    controller.terms[2].point[1]: [0.737, 0.7108, 0.5877, 0.3987]
    controller.terms[2].point[2]: [0.1924, 0.2301, 0.0699, 0.0145]
  save_timeseries: false
figures:
  - {type: tentacle_sweep, id: fig4_sweep_near_target, caption: "Not in the paper: test 2 with the obstacle within d0 of the target shape, N = 4..32: the arm stays clear but settles off the target"}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - {kind: check, metric: arm.target_shape_obstacle_distance, op: le, value: 0.1, over: all,
     claim: "Construction: every placement of this sweep lies within d0 = 0.1 m of the target shape",
     note: "the sweep's construction"}
  - {kind: paper, metric: arm.obstacle_min_distance, op: gt, value: 0.025, over: rate, min_rate: 1.0, figure: fig4,
     claim: "Test 2 near the target, N = 4..32: every point of the arm stays clear of the obstacle (min distance > D/2 = 25 mm)",
     quote: "the repulsive potential acts like a potential barrier around the Γ -obstacle region that cannot be travesed by the robot's configuration"}
  # Finding: the target is not reached. Pinned: no point reaches it (rate 0), and the offsets stay in the
  # measured band (with a factor ~2 of tolerance either way).
  - {kind: finding, metric: arm.final_max_joint_to_target, op: le, value: 1.0e-4, over: rate, max_rate: 0.0,
     figure: fig4,
     claim: "Within d0 of the target shape the arm does NOT end on it: 0 of 16 points within 0.1 mm of Gamma_T",
     quote: "Fig. 4. Motion of the arm towards target position.", note: "Measured (16 points: 4 placements within d0 of the target shape x N = 4, 8, 16, 32): no point ends on the target; every joint-to-target maximum lies in 3.4-55.6 mm (angles 0.005-0.070 rad off p_T). The repulsion does not vanish at p_T when the point lies within d0 of the target shape, so p_T is not the equilibrium of Pi_att + Pi_rep (eq 36): the arm settles where the PD's pull balances eq 23's push. The paper's obstacle is not given; its Fig 4 reaches the target, so it lay beyond d0 of the target shape."}
  - {kind: finding, metric: arm.final_max_joint_to_target, op: ge, value: 1.5e-3, over: all, figure: fig4,
     claim: "Within d0 of the target shape every point ends >= 1.5 mm off Gamma_T (measured 3.4-55.6 mm)",
     quote: "Fig. 4. Motion of the arm towards target position.", note: "Measured (16 points: 4 placements within d0 of the target shape x N = 4, 8, 16, 32): no point ends on the target; every joint-to-target maximum lies in 3.4-55.6 mm (angles 0.005-0.070 rad off p_T). The repulsion does not vanish at p_T when the point lies within d0 of the target shape, so p_T is not the equilibrium of Pi_att + Pi_rep (eq 36): the arm settles where the PD's pull balances eq 23's push. The paper's obstacle is not given; its Fig 4 reaches the target, so it lay beyond d0 of the target shape."}
  - {kind: finding, metric: arm.final_max_joint_to_target, op: le, value: 0.1, over: all, figure: fig4,
     claim: "... and <= 0.1 m off (measured at most 55.6 mm): a shifted equilibrium, not a trap elsewhere",
     quote: "Fig. 4. Motion of the arm towards target position.", note: "Measured (16 points: 4 placements within d0 of the target shape x N = 4, 8, 16, 32): no point ends on the target; every joint-to-target maximum lies in 3.4-55.6 mm (angles 0.005-0.070 rad off p_T). The repulsion does not vanish at p_T when the point lies within d0 of the target shape, so p_T is not the equilibrium of Pi_att + Pi_rep (eq 36): the arm settles where the PD's pull balances eq 23's push. The paper's obstacle is not given; its Fig 4 reaches the target, so it lay beyond d0 of the target shape."}

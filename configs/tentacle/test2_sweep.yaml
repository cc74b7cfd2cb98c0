# Test 2 as a sweep (issue 13): the paper gives neither the obstacle point nor N's role, so test 2's
# statements are checked over obstacle placements ALONG THE FREE ARM'S PATH (test 1's motion) and over
# N = 4, 8, 16, 32. This file holds the placements whose distance to the target shape exceeds d0 = 0.1 m
# (the repulsion then vanishes at p_T, which stays the closed loop's exact equilibrium, so "ends near the
# target" must hold); test2_sweep_near_target.yaml holds those within d0 of it (the equilibrium shifts).
# Each point is a position of the free arm at a time t, shifted 5 mm off the plane x = z in which the free
# arm moves (+x, -z, as test2.yaml), so that the arm is pushed round it rather than head-on:
#   tip,   t = 0.04 s: (0.0586, 0.7935, 0.0589) -> (0.0636, 0.7935, 0.0539)
#   tip,   t = 0.06 s: test2.yaml's point (0.095, 0.785, 0.085)
#   tip,   t = 0.10 s: (0.1304, 0.7703, 0.1339) -> (0.1354, 0.7703, 0.1289)
#   s = 0.6 m (mid-arm), t = 0.06 s: (0.0473, 0.5948, 0.0475) -> (0.0523, 0.5948, 0.0425)
# eta = 0.02, d0 = 0.1 as test2.yaml. The whole-arm metrics (arm.*) of every point come from the
# tentacle_motion analysis's point_metrics (exact point-to-polyline distance at the 2 ms samples).
extends: test2.yaml
description: "Test 2 over 4 obstacle placements on the free path (beyond d0 of the target) x N = 4, 8, 16, 32"
sweep:
  grid:
    plant.segments: [4, 8, 16, 32]
  zip:  # the obstacle point's coordinates (sweep values are numbers), in lock-step
    controller.terms[2].point[0]: [0.0636, 0.095, 0.1354, 0.0523]
    controller.terms[2].point[1]: [0.7935, 0.785, 0.7703, 0.5948]
    controller.terms[2].point[2]: [0.0539, 0.085, 0.1289, 0.0425]
  save_timeseries: false
analysis:
  start_detail: 0   # no Fig 6c tables per point (no time series are kept)
sim:
  batch_size: 1   # one point per LSODA run: a batch would share one step size (and N differs anyway)
  # looser than test2.yaml's 1e-8 / 1e-10 to halve the cost: on test2.yaml's point the closest approach
  # changes by 4e-9 m and the final joint error by 2e-10 m (N = 4 and 32), far below the claims' 25 mm
  # and 0.1 mm
  rtol: 1.0e-6
  atol: 1.0e-8
figures:
  - {type: tentacle_sweep, id: fig4_sweep, caption: "Not in the paper: test 2 over 4 obstacle placements on the free path (beyond d0 of the target) and N = 4..32"}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # Rates over the 16 points (4 placements x 4 N). The paper's statements hold for every placement, so the
  # passing rate must be 1 (min_rate: 1.0); thresholds as test2.yaml.
  - {kind: check, metric: arm.target_shape_obstacle_distance, op: gt, value: 0.1, over: all,
     claim: "Construction: every placement of this sweep lies more than d0 = 0.1 m from the target shape",
     note: "the sweep's construction (test2_sweep_near_target.yaml holds the others)"}
  - {kind: paper, metric: arm.obstacle_min_distance, op: gt, value: 0.025, over: rate, min_rate: 1.0, figure: fig4,
     claim: "Test 2 over placements on the free path and N = 4..32: every point of the arm stays clear of the obstacle (min distance > D/2 = 25 mm)",
     quote: "the repulsive potential acts like a potential barrier around the Γ -obstacle region that cannot be travesed by the robot's configuration"}
  - {kind: paper, metric: arm.final_max_joint_to_target, op: le, value: 1.0e-4, over: rate, min_rate: 1.0, figure: fig4,
     claim: "Test 2 over placements and N: the arm ends on the target shape, every joint within 0.1 mm of Gamma_T",
     quote: "Fig. 4. Motion of the arm towards target position."}
  - {kind: check, metric: arm.e_final_abs, op: le, value: 1.0e-4, over: all, figure: fig5,
     claim: "Test 2 over placements and N: the whole-arm error converges, |e(t_final)| <= 1e-4 rad m",
     note: "guaranteed once the repulsion vanishes at p_T (every placement here is beyond d0 of it)"}

# Test 2's sweep (test2_sweep.yaml), the placements on the free path WITHIN d0 = 0.1 m of the target
# shape: there the repulsion does not vanish at p_T, so p_T is no longer the closed loop's equilibrium and
# the arm settles where the PD's pull balances the repulsion. Points (free arm at t, shifted 5 mm off x = z):
#   tip,   t = 0.2 s: (0.1859, 0.737, 0.1974) -> (0.1909, 0.737, 0.1924)
#   tip,   t = 0.4 s: (0.2149, 0.7108, 0.2351) -> (0.2199, 0.7108, 0.2301)  (14 mm from the target tip)
#   s = 0.6 m, t = 0.1 s: (0.074, 0.5877, 0.0749) -> (0.079, 0.5877, 0.0699)
extends: test2_sweep.yaml
description: "Test 2 with obstacle placements within d0 of the target shape x N = 4, 8, 16, 32"
sweep:
  grid:
    plant.segments: [4, 8, 16, 32]
  zip:
    controller.terms[2].point:
      - [0.1909, 0.737, 0.1924]
      - [0.2199, 0.7108, 0.2301]
      - [0.079, 0.5877, 0.0699]
  save_timeseries: false
expect:
  - {metric: arm.target_shape_obstacle_distance, op: le, value: 0.1, over: all,
     claim: "Construction: every placement of this sweep lies within d0 = 0.1 m of the target shape"}
  - {metric: arm.obstacle_min_distance, op: gt, value: 0.025, over: all, figure: fig4,
     claim: "Test 2 near the target: every point of the arm stays clear of the obstacle (min distance > D/2)"}

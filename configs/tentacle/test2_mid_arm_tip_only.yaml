# test2_mid_arm with eq 23 applied at the TIP only (weighted by l, the strongest tip-only reading): the
# tip never comes within d0 of this obstacle, so the repulsion never acts and the arm's middle passes the
# point as closely as the free arm does (5.0 mm). Records that a tip-only repulsion is not enough.
extends: test2_mid_arm.yaml
description: "As test2_mid_arm with the repulsion at the tip only: the arm's middle hits the obstacle"
controller:
  terms:
    - {type: tentacle_gravity_compensation, name: gravity}
    - {type: tentacle_shape_pd, name: shape, k1: 12.5, k2: 1.58, target: linear, value: 0.7853981633974483}
    - {type: tentacle_repulsion, name: repulsion, point: [0.035, 0.497, 0.028], eta: 0.02, d0: 0.05,
       points_per_segment: 8, acts_on: tip}
figures: []
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - {kind: check, metric: arm.obstacle_min_distance, op: lt, value: 0.025,
     claim: "Tip-only repulsion: the arm's middle comes within D/2 = 25 mm of the obstacle (a collision)",
     note: "why the repulsion must act on every point (a reading the paper does not use): a contrast, not a paper statement"}
  - {kind: check, metric: term_peak_control.repulsion, op: eq, value: 0.0,
     claim: "Tip-only repulsion never acts: the tip stays beyond d0 of this obstacle", note: "the scene's construction"}

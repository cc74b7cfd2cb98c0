# The hard scene at half the step (5 ms): R~2 around the 0/0 of beta must not depend on the step. Unguarded
# (relative_speed_floor: 0) R~2 peaked at Rbar = 20 m at 10 ms and 6.7 m at 5 ms (the direction of a
# vanishing relative velocity); with the guard the peak is R + h/(r beta) on the branch the guard leaves,
# the same at both steps.
extends: hard_scene.yaml
name: harmonic_smc/hard_scene_fine
description: "The hard scene at dt = 5 ms: the security radius is step-size independent through beta's 0/0."
figures: []
sim:
  dt: 0.005
expect:
  # 1 m = R: the scale of a security circle (the unguarded peaks differ by 13 m); a guard that works gives
  # the same branch, and R + h/(r beta) on it, at both steps.
  - kind: check
    metric: radius_step_change
    op: le
    value: 1.0
    distance_from: {run: harmonic_smc/hard_scene, metrics: [security_radius_max.obstacle2]}
    note: "|R2 peak at 5 ms - R2 peak at 10 ms| <= R = 1 m: the radius through the 0/0 of beta does not depend on the integration step."
    claim: "hard scene: R2's peak is step-size independent (5 ms vs 10 ms within R = 1 m)"
  - {kind: paper, metric: collided, op: eq, value: false,
     quote: "As it is apparent, the robot correctly avoids the obstacles and reaches the goal point.",
     claim: "hard scene at 5 ms: the robot's disc never touches either obstacle"}

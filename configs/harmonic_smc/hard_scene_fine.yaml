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
  # The work-energy balance under step refinement (issue 18 item 3). The sign law switches inside a step, so
  # RK4 is first order here (not the smooth order bound of energy_balance): measured residual 5.2 % of the
  # energy the run moves at 10 ms, 2.4 % at 5 ms (ratio 0.48; the scenario: 3.9 / 2.0 / 1.0 % at 10 / 5 /
  # 2.5 ms). A correct plant's residual vanishes with the step; a dropped or wrong term of eqs 2-3 leaves an
  # O(1) residual that halving the step does not shrink. Threshold 2^-1/2 = 0.71: convergence of order >= 1/2.
  - kind: check
    metric: energy_residual
    op: le
    value_from: {run: harmonic_smc/hard_scene, factor: 0.7071}
    note: "physics, not the paper (pfnav/analysis/energy.py): E = m vC^2/2 + J omega^2/2 from the spec; the work through RK4's stages. Order >= 1/2 under halving dt."
    claim: "work-energy balance of eqs 2-3 converges under step refinement: the residual at 5 ms <= 2^-1/2 x the residual at 10 ms"

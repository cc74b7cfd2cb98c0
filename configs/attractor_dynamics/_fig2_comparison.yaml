# Fig-2 comparison (base): every controller gets the same stochastic force on its heading rate and the
# same start perturbations, over 20 sweep points.
# * Stochastic force (eq 23's f_stoch, which the paper adds to NLAD "to guarantee that the system escapes
#   from a repeller within a limited time"): Q = 1e-3 rad^2/s held 0.05 s, the values of the Fig 7 run.
#   Point i's force comes from default_rng([sim.seed, i]) whatever the controller, so PFM and NLAD see
#   the very same force at the same point.
# * Start perturbations: lateral offset y0 in [-2, 2] cm and heading phi0 in [-2, 2] deg (uniform,
#   sweep seed 1, the same 20 draws in the three configs): small against the 0.1 m obstacle, so the
#   robot still "is facing an obstacle".
# Outcomes per point: reached (centre within 5 cm of the target by 60 s), collided (centre within
# R = 0.2 m of the surface: min_clearance < 0.2), trapped (still >= 1 m from the target at 60 s, i.e.
# on the near side of the obstacle).
extends: _fig2_scene.yaml
sweep:
  random:
    n: 20
    seed: 1
    parameters:
      initial.y: {low: -0.02, high: 0.02}
      initial.phi: {low: -0.0349066, high: 0.0349066}

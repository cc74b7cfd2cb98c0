# The trap scene as a comparison of heading controllers (base of trap_nlad, trap_pfm_linear, trap_pfm_sine):
# the disc robot of the Fig-2 scene (heading_robot, R = 0.2 m) starting 1.8 m before the pair's centre
# line, facing the target through the gap, at rest.
# * Perturbations (sweep): lateral offset y0 in [-0.1, 0.1] m and heading phi0 in [-5, 5] deg, 20 draws,
#   sweep seed 1, the same draws in every trap_* heading config; point i's stochastic force from
#   default_rng([sim.seed, i]) whatever the controller (as _fig2_comparison.yaml). Larger than the Fig-2
#   comparison's +-2 cm / +-2 deg: a trap must hold (or not) over a range, not at one symmetric start.
# Outcomes per point: reached (centre within 5 cm of the target by 90 s), trapped (>= 1 m from the target
# at 90 s: still on the near side of the pair), clearance (centre to the nearest surface).
extends: _trap_scene.yaml
plant:
  type: heading_robot
initial: {x: -1.8, y: 0.0, phi: 0.0, v: 0.0}
sweep:
  random:
    n: 20
    seed: 1
    parameters:
      initial.y: {low: -0.1, high: 0.1}
      initial.phi: {low: -0.0872665, high: 0.0872665}

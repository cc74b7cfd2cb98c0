# The trap scene (_trap_scene.yaml, _trap_comparison.yaml) with NLAD (eqs 18-24 + f_stoch), the same terms
# and values as fig2_nlad.yaml, over the same 20 perturbed starts as trap_pfm_linear.yaml.
extends: _trap_comparison.yaml
description: NLAD heading + velocity dynamics + stochastic force in the two-disc trap scene, 20 perturbed starts.
controller:
  terms:
    - {type: nlad_heading, name: heading, lambda_t: 1.0, beta1: 25.790339917193062, beta2: 0.2, periodic: images,
       sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    - {type: nlad_velocity, name: velocity, c1: 10.0, c2: 260.0, psi_dot_max: 0.5, v_max: 0.1, beta2: 0.2,
       sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}}
expect:
  - {kind: paper, figure: trap_comparison, metric: reached, op: eq, value: true, over: rate, min_rate: 1.0,
     quote: "These two attractors correspond to the two possibilities for the motion of the robot, turning right or left. The decision of turning right or left depends on the basin of attraction in which the heading direction lies.",
     claim: "Trap scene: where the PFM point mass is trapped, the NLAD robot turns to one side, goes around the pair and reaches the target in every perturbed run",
     note: "Measured 20/20 in 44.9-51.1 s (the PFM point mass: trapped 16/20, trap_point_mass.yaml)."}
  - {kind: paper, figure: trap_comparison, metric: min_clearance, op: gt, value: 0.25, over: rate, min_rate: 1.0,
     quote: "For the navigation of a robot in the plane, and to the behaviours avoid obstacles and go to target",
     claim: "Trap scene: the NLAD robot keeps its rim more than 5 cm from both discs (centre clearance > R + 0.05 m)",
     note: "Strict: R = 0.2 m plus a stated 5 cm margin (a quarter of R), not contact. Measured 0.346-0.467 m."}

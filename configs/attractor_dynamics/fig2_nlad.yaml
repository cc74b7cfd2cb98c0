# Fig-2 comparison, NLAD (eqs 18-24 + f_stoch), 20 perturbed runs (see _fig2_comparison.yaml); the same
# terms as fig7_nlad_approach.yaml.
extends: _fig2_comparison.yaml
description: NLAD heading + velocity dynamics + stochastic force, 20 perturbed starts.
controller:
  terms:
    # Eqs 18-23; sensor ring = the default (10 sensors 36 deg apart, 54 deg cones, virtual obstacles on the
    # sensor axes as eq 18); gains as Fig 5 (pfnav/heading/PARAMETERS.md).
    - {type: nlad_heading, name: heading, lambda_t: 1.0, beta1: 25.790339917193062, beta2: 0.2, periodic: images,
       sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}}
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    # Eq 24 (V and c's not given, see pfnav/control/nlad_heading.py and fig7_nlad_approach.yaml).
    - {type: nlad_velocity, name: velocity, c1: 10.0, c2: 260.0, psi_dot_max: 0.5, v_max: 0.1, beta2: 0.2,
       sensors: {robot_radius: 0.2, count: 10, dtheta_deg: 54.0, virtual_direction: axis}}
figures:
  - type: trajectories
    id: fig2_comparison
    caption: "Fig-2 scenario (robot facing an obstacle, target behind it), 20 runs each with the same stochastic force and start perturbations: PFM eq 14, PFM eq 15 and NLAD."
    runs: {"PFM linear (eq 14)": attractor_dynamics/fig2_pfm_linear, "PFM sine (eq 15)": attractor_dynamics/fig2_pfm_sine,
           "NLAD (eqs 18-24)": attractor_dynamics/fig2_nlad}
expect:
  - {kind: paper, figure: fig2_comparison, metric: reached, op: eq, value: true, over: rate, min_rate: 1.0,
     quote: "The obvious advantage of this method is the asymptotical stability of the entire control scheme, making the system concomitantly robust against perturbations.",
     claim: "Fig-2 scene: the NLAD robot goes around the obstacle to the target in every perturbed run"}
  - {kind: paper, figure: fig2_comparison, metric: min_clearance, op: gt, value: 0.25, over: rate, min_rate: 1.0,
     quote: "For the navigation of a robot in the plane, and to the behaviours avoid obstacles and go to target",
     claim: "Fig-2 scene: the NLAD robot keeps its rim more than 5 cm from the obstacle (centre clearance > R + 0.05 m) in every run",
     note: "Strict (issue 21): R = 0.2 m plus a stated 5 cm margin, not contact (>= R passed at contact). Measured 0.515-0.603 m (centre)."}

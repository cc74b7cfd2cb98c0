# Fig 7 (and the NLAD run of the Fig-2 comparison): an NLAD robot approaches the Fig-2 obstacle; the
# heading phi(t) and the attractors of the heading dynamics at every logged time, shaded by |f'|.
extends: _fig2_scene.yaml
description: NLAD heading + velocity dynamics in the Fig-2 scene; attractors over time from the logged state.
controller:
  terms:
    # Eqs 18-23 without f_stoch. Values derived in pfnav/heading/PARAMETERS.md (same as fig5_nlad.yaml):
    # lambda_t = 1 /s sets the time unit; beta2 = 0.2 m and R = 0.2 m are round choices;
    # beta1 = lambda_t exp(0.65 / beta2) = e^3.25 = 25.79 /s puts the pitchfork d* = beta2 ln(beta1/lambda_t)
    # at the paper's 65 cm; dtheta = 88.75 deg (sigma(0.2 m) = 55.9 deg) puts the back transition at 20 cm.
    # Four sensors at 0, +-90, 180 deg (nearly contiguous cones); forcelets periodised by their images.
    - type: nlad_heading
      name: heading
      lambda_t: 1.0
      beta1: 25.790339917193062
      beta2: 0.2
      periodic: images
      sensors: {robot_radius: 0.2, angles_deg: [0.0, 90.0, 180.0, -90.0], dtheta_deg: 88.75, max_range: .inf}
    # f_stoch: Q = 1e-3 rad^2/s (heading std sqrt(Q/2a) ~ 1.8 deg in an attractor of slope a = 0.5 /s):
    # large enough to leave the repeller at phi = 0 within ~ a few 1/|f'| after the pitchfork, small
    # enough not to blur the attractor tracking. Held for 0.05 s (10 RK4 steps).
    - {type: heading_noise, name: noise, strength: 1.0e-3, hold: 0.05}
    # Eq 24, V and c's not given (see pfnav/control/nlad_heading.py): V = min(psi_dot_max * distance, v_max)
    # for the target and the closest reading; eq 25 with "<<" as a factor 10: c1 = 10 >= 10 lambda_t,
    # c2 = 260 >= 10 beta1 = 258. psi_dot_max = 0.5 rad/s keeps the fixed points slower than the heading's
    # relaxation (|f'| ~ 0.5-1 /s in the attractors of Fig 5); v_max = 0.3 m/s a modest robot.
    - type: nlad_velocity
      name: velocity
      c1: 10.0
      c2: 260.0
      psi_dot_max: 0.5
      v_max: 0.1
      beta2: 0.2
      sensors: {robot_radius: 0.2, angles_deg: [0.0, 90.0, 180.0, -90.0], dtheta_deg: 88.75, max_range: .inf}
analysis:
  type: heading_attractors
  term: heading
  velocity_term: velocity
  n_grid: 1024               # headings per logged sample before brentq refinement
  # Tracking claim, over 8 noise realisations (batch rows r = 0..7, force from default_rng([seed, r]);
  # realisation 0 is the one drawn in Fig 7). The pitchfork distance (0.65 m) is crossed at t ~ 8.7 s;
  # the heading then sits on the new repeller until the stochastic force pushes it out (up to 74-90 deg
  # from the nearest attractor around t ~ 10 s: the attractors run away as sqrt(d* - d)). Measured, the
  # heading stays within 8 deg of an attractor from t = 11.8, 15.3, 17.2, 15.1, 14.0, 12.2, 15.2, 15.0 s
  # on (realisations 0-7): the escape time from the repeller is random. So the claim: in every
  # realisation, after an 18 s settling time, within 8 deg (the lag of a relaxation rate ~ 1 /s behind
  # attractors that move at ~ v/d).
  realisations: 8
  settle_time: 18.0
  angle_deg: 8.0
figures:
  - type: heading_attractors
    id: fig7
    caption: "Fig. 7. Temporal evolution of heading direction (black line) and attractors (green diamonds) using NLAD. The color of the diamonds give us information of the strength of the attractors: the darker they are, more stable are."
  - type: trajectories
    id: fig2_comparison
    caption: "Fig-2 scenario (robot facing an obstacle, target behind it): paths of PFM eq 14, PFM eq 15 and NLAD."
    runs: {"PFM linear (eq 14)": attractor_dynamics/fig2_pfm_linear, "PFM sine (eq 15)": attractor_dynamics/fig2_pfm_sine,
           "NLAD (eqs 18-24)": attractor_dynamics/fig7_nlad_approach}
expect:
  - {metric: tracking.max_offset_deg, op: le, value: 8.0, figure: fig7,
     claim: "Fig 7: in all 8 noise realisations, after an 18 s settling time the heading stays within 8 deg of an attractor"}
  - {metric: tracking.samples_without_attractor, op: eq, value: 0, figure: fig7,
     claim: "Fig 7: the heading dynamics has an attractor at every logged time"}
  - {metric: final_goal_error, op: le, value: 0.06, figure: fig2_comparison,
     claim: "Fig-2 scene: the NLAD robot goes around the obstacle to the target (5 cm tolerance + one 0.05 s sample)"}
  - {metric: min_clearance, op: ge, value: 0.3, figure: fig2_comparison,
     claim: "Fig-2 scene: the NLAD robot's rim keeps >= 10 cm from the obstacle (centre clearance >= R + 0.1 m)"}
  - {metric: tracking.stays_within_from, op: le, value: 18.0, figure: fig7,
     claim: "Fig 7: in every realisation the heading is within 8 deg of an attractor for good by t = 18 s"}
  - {metric: realisations_reached, op: eq, value: 8, figure: fig7,
     claim: "Fig-2 scene: the NLAD robot reaches the target in all 8 noise realisations"}

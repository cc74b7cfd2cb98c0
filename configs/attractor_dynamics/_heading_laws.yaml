# attractor_dynamics: the heading laws of the Fig-2 snapshot analyses (base file of fig1, fig3-fig6).
# Every value the paper leaves open (units m, s, rad; derivation and measurements in
# pfnav/heading/PARAMETERS.md), and whether it is FITTED to one of the paper's numbers:
# * Scene (Fig 2): obstacle straight ahead at rim distance d, target straight behind it (psi_t = 0).
#   Disc obstacle of radius 0.1 m, the same as in the time simulations.
# * NLAD (eqs 18-23 without f_stoch): lambda_t = 1 /s sets the time unit (fixed points only depend on
#   beta1/lambda_t); beta2 = 0.2 m, R = 0.2 m round choices.
#   FITTED: beta1 = lambda_t exp(0.65/beta2) = e^3.25 = 25.79 /s, so that f'(psi_t) = -lambda_t +
#   beta1 exp(-d/beta2) vanishes at the paper's 65 cm while only the central sensor sees the pole (d* =
#   beta2 ln(beta1/lambda_t); the printed formula is garbled). The 65 cm pitchfork is therefore a check,
#   not a reproduction.
#   NOT fitted: the sensor ring, "n low-level distance sensors": 10 sensors 36 deg apart, cones of
#   dtheta = 54 deg = 1.5 x the spacing (every direction is seen by one or two sensors), virtual
#   obstacle on the sensor axis psi_i = phi + theta_i as eq 18 says. Chosen among the round layouts
#   "n evenly spaced sensors, cone 1.5 x spacing" (n = 6, 8, 10, 12 put the back transition at 0.205,
#   0.21, 0.19, 0.135 m); the back transition (20 cm in the paper) is a measured result here, and
#   fig5_robustness.yaml sweeps it over the layout, dtheta, beta2, R and beta1/lambda_t.
#   Eq 18 is made 2 pi-periodic by summing its images (wrapping it literally adds a jump attractor).
# * PFM (eqs 4-7, 14, 15): xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m, target 0.5 m behind the obstacle
#   surface, k = 1; F = F_a + F_r points to the target for d > 0.241 m and away from the obstacle below.
paper: attractor_dynamics
analysis:
  heading:
    obstacle_radius: 0.1
    nlad:
      lambda_t: 1.0
      beta1: 25.790339917193062
      beta2: 0.2
      periodic: images
      sensors: {robot_radius: 0.2, count: 10, arc_deg: 360.0, dtheta_deg: 54.0, virtual_direction: axis,
                max_range: .inf}
    pfm: {xi: 1.0, eta: 0.02, d0: 0.5, target_gap: 0.5, k: 1.0}

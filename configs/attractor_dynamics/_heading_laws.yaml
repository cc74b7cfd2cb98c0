# attractor_dynamics: the heading laws of the Fig-2 snapshot analyses (base file of fig1, fig3-fig6).
# Every value the paper leaves open, derived in pfnav/heading/PARAMETERS.md (units m, s, rad):
# * Scene (Fig 2): obstacle straight ahead at rim distance d, target straight behind it (psi_t = 0).
#   Disc obstacle of radius 0.1 m (the same as in the time simulations; any radius < 0.75 m is seen by
#   the central sensor only for d >= 0.1 m, so the counts are those of a thin pole).
# * NLAD (eqs 18-23 without f_stoch): lambda_t = 1 /s sets the time unit (fixed points only depend on
#   beta1/lambda_t); beta2 = 0.2 m, R = 0.2 m round choices; beta1 = lambda_t exp(0.65/beta2) = e^3.25 =
#   25.79 /s so that f'(psi_t) = -lambda_t + beta1 exp(-d/beta2) vanishes at the paper's 65 cm
#   (d* = beta2 ln(beta1/lambda_t); the printed formula is garbled); dtheta = 88.75 deg so that the
#   forcelet's tails make the back (pi) an attractor below 20 cm (sigma(0.2 m) = 55.9 deg, eq 20);
#   four sensors at 0, +-90, 180 deg (nearly contiguous cones, 1.25 deg gaps); eq 18 made 2 pi-periodic
#   by summing its images (wrapping it literally adds a spurious jump attractor at the back: 3+3 counts).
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
      sensors: {robot_radius: 0.2, angles_deg: [0.0, 90.0, 180.0, -90.0], dtheta_deg: 88.75, max_range: .inf}
    pfm: {xi: 1.0, eta: 0.02, d0: 0.5, target_gap: 0.5, k: 1.0}

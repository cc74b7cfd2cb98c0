# Test 1 (section 4.1): the arm moves from the horizontal line along OY (eq 26) to the target shape of
# eq 27, theta_T = q_T = (pi/4) s, in a free workspace; Figs 1-3.
extends: _base.yaml
description: "Test 1: free workspace, from theta = q = 0 to theta_T = q_T = (pi/4) s"
analysis:
  type: tentacle_motion
  shape_term: shape
  # Test 2's obstacle point, only MEASURED here (no repulsion): the free arm's tip passes 7.8 mm from it,
  # i.e. the arm's surface (radius D/2 = 25 mm) would hit it, so the repulsion of test 2 matters.
  obstacle_point: [0.095, 0.785, 0.085]
figures:
  - {type: tentacle_arm_3d, id: fig1, caption: "Fig. 1. Motion of the arm towards target position.", until: 1.0}
  - {type: tentacle_phase, id: fig2, caption: "Fig. 2. Phase portrait of the evolution of the system"}
  - type: tentacle_coordinates
    id: fig3
    caption: "Fig. 3. a. Evolution of the generalized coordinates; b. Evolution of their derivatives; c. Evolution of accelerations of the model"
    until: 1.0
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  # Tolerances: the initial error is e(0) = -0.503 rad m; the closed loop's slow mode decays as e^-7.9t,
  # so after 2 s e is ~1e-7 of it. 1e-4 rad m (2e-4 of e(0)) and 1e-3 rad m/s leave room for integrator
  # tolerances while excluding anything that has not converged (at t = 1 s |e| is still 2e-4).
  # Kinds. With exact gravity compensation and the PD, Pi_att is the closed loop's potential and p_T its
  # unique minimum, damped: e, e' -> 0 is guaranteed by section 3.2's own argument, so those two are checks.
  # That the arm ENDS ON THE TARGET SHAPE is the paper's statement for Figs 1-2, and it is NOT guaranteed
  # by construction here: the compensation is eq 12's gradient computed from the nominal rho, g, l (never
  # the plant's own gravity model), and Gamma_T is eq 24 summed in the analysis (never the plant's
  # kinematics). A plant whose gravity, mass distribution or angle frame differ from the paper's (its
  # ablations gravity_sign, point_masses, mass_error, mirrored_q: residual gravity torque, the arm sags by
  # ~rho g (l - s) / k1 times the error; mirrored_theta: the arm ends on the mirror image of Gamma_T)
  # fails these two claims (tests/papers/test_tentacle_power.py).
  - {kind: check, metric: arm.e_final_abs, op: le, value: 1.0e-4, figure: fig2,
     claim: "Test 1: the error of the whole arm converges to zero, |e(t_final)| <= 1e-4 rad m (eq 32)",
     note: "guaranteed by exact gravity compensation and the PD (a damped quadratic potential with its minimum at p_T)"}
  - {kind: check, metric: arm.e_dot_final_abs, op: le, value: 1.0e-3, figure: fig2,
     claim: "Test 1: its derivative converges to zero, |e'(t_final)| <= 1e-3 rad m/s (eq 33)",
     note: "guaranteed by exact gravity compensation and the PD"}
  - {kind: paper, metric: arm.final_max_angle_error, op: le, value: 1.0e-4, figure: fig1,
     claim: "Test 1: the arm reaches the target shape: every |theta_k - theta_T|, |q_k - q_T| <= 1e-4 rad",
     quote: "The phase portrait of evolution can be seen in Figure 2 where it can be observed the stability of the motion by error convergence to zero."}
  - {kind: paper, metric: arm.final_max_joint_to_target, op: le, value: 1.0e-4, figure: fig1,
     claim: "Test 1: every joint ends within 0.1 mm of the target curve Gamma_T",
     quote: "The simulation results are presented in Figure 1 where it can be seen the initial position, the final one as well as the all intermediaty positions."}
  - {kind: check, metric: arm.obstacle_min_distance, op: lt, value: 0.025, figure: fig1,
     claim: "Test 2's obstacle point lies on the free path: without repulsion the arm passes within D/2 = 25 mm of it",
     note: "the construction of test 2's scene (the paper gives no obstacle): measured, not a paper statement"}
  # Figs 3a-c (the paper states no value; checks with thresholds from physics, see pfnav/analysis/tentacle.py).
  - {kind: check, metric: arm.peak_acceleration_vs_rods, op: le, value: 1.0e-6, figure: fig3,
     claim: "Fig 3c: the peak acceleration (12,300 rad/s^2 at t = 0, the stiff start) is the rods' M_rods(0)^-1 k1 h p_T within 1e-6",
     note: "physics: at rest the PD's pull k1 h p_T is largest and nothing damps it yet; M_rods is built in the analysis from eq 24's rods (eq 11's string), so a wrong mass matrix, mass distribution or gravity in the plant fails it (rotary inertia: 3 % at N = 4)"}
  - {kind: check, metric: arm.e_decay_rate_in_bracket, op: ge, value: 0.0, figure: fig3,
     claim: "Figs 3a-b: the coordinates settle at the closed loop's slow rates: e's decay rate (fit over the last second) >= k1/k2 = 7.91 /s",
     note: "physics: the loop linearised about p_T has slow rates r(mu) in [k1/k2, r(mu_max)], mu the eigenvalues of M_rods(p_T); the metric is (rate - k1/k2) / (r(mu_max) - k1/k2)"}
  - {kind: check, metric: arm.e_decay_rate_in_bracket, op: le, value: 1.0, figure: fig3,
     claim: "Figs 3a-b: ... and <= the slowest rate of the heaviest mode r(mu_max) = 8.78 /s",
     note: "physics: as above"}
  - {kind: check, metric: arm.final_max_rate, op: le, value: 1.0e-3, figure: fig3,
     claim: "Fig 3b: every rate settles: max |theta_k'|, |q_k'| <= 1e-3 rad/s at t_final (k1/k2 times the angles' 1e-4 rad)",
     note: "on the slow manifold p' = -(k1/k2)(p - p_T)"}

# tentacle: "Obstacle avoidance for redundant manipulators using artificial potential method", section 4.
# Base file shared by test1 (free workspace) and test2 (with an obstacle point); files starting with "_" are
# bases, not run on their own.
paper: tentacle
plant:
  type: tentacle_arm
  # The paper's arm: 4 links of l_i = 0.2 m, l = 0.8 m, rho = 0.07 kg/m, D = 0.05 m (section 4.1). The
  # continuum of the paper is the limit N -> infinity; convergence.yaml shows that the motion converges
  # (second order) as N doubles, and N = 4 is the paper's own link count. Each segment is a uniform rigid
  # rod (mass rho h, perpendicular inertia m h^2/12: eq 11's string, rho/2 int |r'(s)|^2 ds, exactly, for
  # angles constant on the segment; no rotary inertia of the cross-section, which eq 11 does not have:
  # ablation rotary_inertia adds it); the equations of motion are derived from eqs 24-25 and eq 12 with
  # Lagrange's equations (the printed eq 11 is garbled): see pfnav/plants/tentacle_arm.py. D = 0.05 m is
  # the arm's diameter: its surface radius D/2 is the clearance of test 2.
  segments: 4
  length: 0.8
  density: 0.07
  diameter: 0.05
  gravity: 9.81        # along -z (eq 12: E_pot = rho g int int sin q ds' ds grows with z)
controller:
  terms:
    # eqs 16-17: F = + dE_pot/dp - dPi/dp - K p'. The gravity compensation cancels dE_pot/dp, so that
    # Pi becomes the potential of the closed loop and p_T its minimum.
    - {type: tentacle_gravity_compensation, name: gravity}
    # eqs 29-31 (= -dPi_att/dp - K p', eqs 18-20 with k = k1): k1 = 12.5, k2 = 1.58 are read as DENSITIES
    # (per metre of arm: eq 18 is the functional derivative of eq 15), so segment k gets
    # h (-k1 e_k - k2 e_k'), the exact gradient of the discretised eq 15 (N-independent meaning).
    # Target: eq 27 (and eq 35) give theta_T = q_T = (pi/4) s; eq 28 (and eq 37) write the constant pi/4
    # inside Pi_att. DEFAULT: eq 27 (target: linear, slope pi/4 rad/m), because the paper states the target
    # shape twice as (pi/4) s and builds Pi_att "according with (15)", i.e. centred at that p_T; eq 28's
    # constant reads as (pi/4) s with the s dropped. `target: constant` (value pi/4 rad) runs eq 28
    # literally (test1_constant_target.yaml). theta_T, q_T are evaluated at the segment midpoints.
    - {type: tentacle_shape_pd, name: shape, k1: 12.5, k2: 1.58, target: linear, value: 0.7853981633974483}
# initial: theta = q = 0 for every s (eqs 26, 34: the arm straight along OY, horizontal) = the default
# (every state 0), so no `initial:` entries are needed.
analysis:
  type: tentacle_motion
  shape_term: shape
sim:
  # The paper's gains on this light arm (0.056 kg) make a stiff system: the slow mode decays at
  # ~k1/k2 = 7.9 /s (overdamped), the fastest at ~k2 h / (smallest eigenvalue of M) ~ 8000 /s for N = 4
  # (1.6e5 /s at N = 32), so fixed-step RK4 would need dt <= 3e-4 (RK4 at 5e-4 is reported failed by the
  # step-doubling check, not `ok`). LSODA (scipy, switching to a stiff method) is used instead, with the
  # arm's analytic Jacobian (plant and terms: pfnav/plants/tentacle_arm.py), so that N = 32 costs ~4-6x
  # N = 4 (python -m pfnav.bench_tentacle); RK4 at dt = 2e-4 agrees with it to 3e-9 m in the tip and 4e-5
  # in the states over 0-0.4 s, tests/papers/test_tentacle.py checks it.
  # t_final = 2 s: e has decayed by e^-7.9t to ~1e-7 of its initial value.
  integrator: solve_ivp
  method: LSODA
  rtol: 1.0e-8
  atol: 1.0e-10
  t_final: 2.0
  dt: 0.002           # solve_ivp: only the output grid (t_eval); the steps are adaptive
  record_dt: 0.002    # the fast initial phase (velocities jump within ~5 ms) is resolved in Figs 3c, 6c

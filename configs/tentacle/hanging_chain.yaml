# Not in the paper: a check that sees the arm's INERTIA (the controlled runs of tests 1-2 are overdamped,
# nearly kinematic, so their claims hardly depend on M(p)). The passive arm (no control) hangs under
# gravity and swings with a small amplitude (every segment pulled aside by 0.01 rad out of the vertical
# plane, released at rest). Its lowest frequencies are FITTED TO THE SIMULATED MOTION (FFT peaks of
# int (q - q_hang) ds, refined by a least-squares fit of sinusoids; pfnav/analysis/tentacle_passive.py)
# and compared with
#   - the continuum hanging chain (a heavy string): omega_n = (j_{0,n} / 2) sqrt(g / L), L = 0.8 m:
#     4.2106, 9.6651, 15.1517 rad/s;
#   - the linearised N-rod chain: omega^2 = eig(C^-1 K), built in the analysis from the rods' geometry.
# Gravity along -y (the world rotated by 90 deg about x): the hanging arm then lies along -y, where
# (theta, q) = (pi, 0) is regular; along the paper's -z it would sit on cos q = 0, where theta is
# undefined. The rotation changes nothing physical (gravity_direction only enters V).
# Coriolis/centrifugal terms are quadratic in the velocities and do not enter small oscillations:
# passive_energy.yaml sees them.
# Run at other N with --set plant.segments=N (the analysis sets the N-independent initial shape itself).
paper: tentacle
description: "Passive hanging arm, small oscillations: simulated frequencies vs the hanging chain"
plant:
  type: tentacle_arm   # the paper's arm (as _base.yaml): 4 links of 0.2 m, rho = 0.07 kg/m, D = 0.05 m
  segments: 4
  length: 0.8
  density: 0.07
  diameter: 0.05
  gravity: 9.81
  gravity_direction: [0.0, -1.0, 0.0]
controller:
  terms: []
analysis:
  type: tentacle_hanging_chain
  amplitude: 0.01    # rad: the amplitude-dependent frequency shift ~ amplitude^2 / 16 ~ 6e-6, negligible
  modes: 3
sim:
  # undamped and not stiff (the fastest mode at N = 32 is ~1e2 rad/s): LSODA (Adams), tight tolerances
  # so that the fit is limited by the model, not the integrator. 10 s = 6.7 periods of the lowest mode.
  integrator: solve_ivp
  method: LSODA
  rtol: 1.0e-10
  atol: 1.0e-12
  t_final: 10.0
  dt: 0.005
  record_dt: 0.005
figures:
  - {type: tentacle_hanging_chain, id: hanging_chain,
     caption: "Not in the paper: the passive hanging arm's simulated oscillation and its frequencies vs the hanging chain"}
expect:
  # Tolerances, a priori. (a) Continuum: the model is eq 11's string cut into N uniform rods (no rotary
  # inertia of the cross-section); the discretisation shifts the lowest mode, whose shape spans the whole
  # arm, by a fraction of 1/(2N)^2 <= 1.6 % (measured 0.18 % at N = 4); 1 % in frequency is 2 % in
  # inertia: a mass matrix off by more than that fails (point masses at the segment ends: -5.5 %). Higher modes resolve the arm's discretisation (mode 2 at N = 4 is several %
  # off the string), so only mode 1 is compared with the continuum. (b) Linearisation: the same model, so
  # only the fit (6.7 periods, tight tolerances) and the amplitude (6e-6) separate them: 1e-3.
  - {kind: check, metric: lowest_vs_continuum_relative, op: le, value: 0.01, figure: hanging_chain,
     claim: "The passive arm's lowest simulated frequency is the hanging chain's (j_01/2) sqrt(g/L) = 4.21 rad/s within 1 %",
     note: "not in the paper: physics of the continuum the paper models; sees the mass matrix and its distribution (ablations inertia_coupling, inertia_x10, point_masses, gravity_sign)"}
  - {kind: check, metric: lowest_vs_linearised_relative, op: le, value: 1.0e-3, figure: hanging_chain,
     claim: "The lowest simulated frequency agrees with the N-rod linearisation eig(C^-1 K) within 1e-3",
     note: "not in the paper: the simulated nonlinear model against the string's linearisation, built independently from the nominal rho, l, g"}
  - {kind: check, metric: max_vs_linearised_relative, op: le, value: 1.0e-3, figure: hanging_chain,
     claim: "The three lowest simulated frequencies agree with the N-rod linearisation within 1e-3",
     note: "not in the paper: as above, for modes 1-3 (sees the rotary inertia m D^2/16 that eq 11 lacks: mode 3 shifts by 1.2 % at N = 4)"}

# Not in the paper: a check that sees the arm's Coriolis and centrifugal terms (they are quadratic in the
# velocities, so small oscillations (hanging_chain.yaml) and the overdamped controlled runs hardly see
# them). The passive arm (no control, no damping) is released from a large deflection: every segment at
# theta = pi - 0.8 (46 deg from hanging, in the plane of gravity), q = 0.3 rad out of it, turning at
# theta' = 0.4 rad/s, so that it swings through the hanging position in 3-D (the tip rods by 4.2 rad at
# N = 32). Released from pi/2 instead, the light tip rods whip round (311 rad at N = 32), which only costs. Lagrange's equations
# conserve the total energy; it is computed in the analysis from the rods' velocities with the nominal
# rho, l, g (eqs 11-12, 24; not from the plant's mass matrix), so dropping the Coriolis or the
# centrifugal part of c(p, p'), a wrong M or mass distribution, or an integrator error shows up as a drift.
# Gravity along -y as in hanging_chain.yaml (keeps the swing away from cos q = 0).
# Run at other N with --set plant.segments=N.
paper: tentacle
description: "Passive large swing: the total energy is conserved"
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
  type: tentacle_passive_energy
  theta: 2.3415926535897933   # pi - 0.8: 46 deg from hanging (from pi/2 the light tip rods whip round at N = 32)
  q: 0.3
  twist: 0.4
sim:
  integrator: solve_ivp
  method: LSODA
  rtol: 1.0e-11
  atol: 1.0e-13
  t_final: 2.0
  dt: 0.002
  record_dt: 0.002
figures:
  - {type: tentacle_energy, id: passive_energy,
     caption: "Not in the paper: a large passive swing of the arm and its total energy"}
expect:
  # 1e-6 of the energy above the hanging rest over 2 s (the issue's tolerance): the integrator's rtol is
  # 1e-11, so the drift of a conservative model stays far below it; a missing or wrong term is O(1).
  - {kind: check, metric: energy_relative_drift, op: le, value: 1.0e-6, figure: passive_energy,
     claim: "A large passive swing conserves the total energy: max |E(t) - E(0)| <= 1e-6 of E(0) - E_hanging over 2 s",
     note: "not in the paper: Lagrange's equations conserve energy; sees the Coriolis and centrifugal terms (ablations coriolis, centrifugal), M and the bodies"}
  - {kind: check, metric: max_angle_swing_rad, op: ge, value: 1.0, figure: passive_energy,
     claim: "The swing is large: some angle moves by more than 1 rad (not a small oscillation)",
     note: "the scene's construction: velocities large enough for the Coriolis terms to matter"}

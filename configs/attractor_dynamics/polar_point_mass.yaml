# Section 4.1: eqs 26-27 are eqs 9-10 in polar coordinates (phi = direction of x', v = |x'| > 0). This run
# is the Cartesian side: the damped unit point mass in the trap scene's U (discs grown by R = 0.2 m, as
# trap_point_mass.yaml), started at (-1.8, 0.45) with x' = (0.6, 0) m/s, so that it passes the upper
# disc's front into the notch and bounces back (F points back there, psi_F in the rear half-plane) while
# v stays > 0; 3 s at dt = 1 ms (see polar_heading_robot.yaml).
# polar_heading_robot.yaml is the polar side; both compare their end points.
extends: _trap_scene.yaml
description: Damped point mass (eqs 9-10) in the trap scene, the Cartesian side of the eq 26-27 equivalence.
plant: {type: point_mass_2d, mass: 1.0, damping: 1.0}
obstacles:
  - name: upper
    shape: {type: grown, shape: {type: circle, center: [0.0, 0.25], radius: 0.1}, by: 0.2}
  - name: lower
    shape: {type: grown, shape: {type: circle, center: [0.0, -0.25], radius: 0.1}, by: 0.2}
initial: {x: -1.8, y: 0.45, vx: 0.6, vy: 0.0}
sim: {t_final: 3.0, dt: 0.001, record_dt: 0.01, stop_at_goal: false}
controller:
  terms:
    - {type: khatib_attractive, name: attractive, xi: 1.0}
    - {type: khatib_repulsive, name: repulsive, eta: 0.02, d0: 0.5}
expect:
  - {kind: check, metric: energy_balance, op: le, value: 1.0, claim: "work-energy balance (E from the bodies' velocities and heights, independent of the plant's mass matrix; RK4 + quadrature tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of the equations of motion breaks it"}
  - {kind: check, metric: final_position_gap, op: le, value: 1.0e-4,
     distance_from: {run: attractor_dynamics/polar_heading_robot, metrics: [final_state.x, final_state.y]},
     claim: "Eqs 9-10 and their polar form eqs 26-27 end at the same point (within 0.1 mm after 3 s)",
     note: "The same check as polar_heading_robot's, seen from this side, so that it fails for a broken plant or Khatib term here too (tolerance derived there)."}

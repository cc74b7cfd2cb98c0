# Section 4.1, the polar side: the heading robot driven by eq 26 (pfm_heading law: polar, phi' =
# -(|F|/v) sin(phi - psi_F)) and eq 27 as printed (pfm_speed without min_speed, v' = |F| cos(phi - psi_F)
# - kd v), F = F_a + F_r of eqs 6-7 at the centre with d from the rim (R = 0.2 m): the same U as
# polar_point_mass.yaml and the same start, phi0 = 0, v0 = 0.6 m/s, dt = 1 ms (the bounce is stiff, see the claim). No stochastic force (eq 9 has none).
# The paper derives eqs 26-27 from eqs 9-10, so both must draw the same path; the check is a physics one:
# it fails for any ingredient of either side that is broken (psi_F's quadrant, the |F| factor, eq 27's
# damping or projection, the turning sense of the kinematics, the Khatib factors, the plant's mass and
# damping).
extends: _trap_scene.yaml
description: PFM in polar form (eqs 26-27) on the heading robot; the same path as the point mass of eqs 9-10.
plant: {type: heading_robot}
initial: {x: -1.8, y: 0.45, phi: 0.0, v: 0.6}
sim: {t_final: 3.0, dt: 0.001, record_dt: 0.01, stop_at_goal: false}
controller:
  terms:
    - {type: pfm_heading, name: heading, law: polar, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
    - {type: pfm_speed, name: speed, kd: 1.0, xi: 1.0, eta: 0.02, d0: 0.5, robot_radius: 0.2}
expect:
  - {kind: check, metric: final_position_gap, op: le, value: 1.0e-4,
     distance_from: {run: attractor_dynamics/polar_point_mass, metrics: [final_state.x, final_state.y]},
     claim: "Eqs 26-27 are eqs 9-10 in polar form: the heading robot ends where the point mass ends (within 0.1 mm after 3 s)",
     note: "Two RK4 integrations of one ODE in two coordinate systems; their gap is the integrators' O(dt^4) error. The path bounces off the notch at 1.6 m/s, where U's curvature (eta/d^4 ~ 500 /s^2) and eq 26's |F|/v are stiff: the gap is 7 cm at dt = 0.01 s and 6 s, 1.8e-5 m at dt = 0.001 s and 3 s (measured; a 10x smaller step shrinks it ~10^3-10^4 times, as 4th order). 1e-4 m is 5x that; every ablation listed moves the end point by centimetres."}
  - {kind: check, metric: state_min.v, op: gt, value: 0.05,
     claim: "v stays > 0 on the compared stretch (eq 26 holds for v > 0)",
     note: "The comparison is meaningful only while phi = direction of x' is defined."}

# The trap scene (_trap_scene.yaml) with Khatib's PFM as the paper states it: the damped unit point mass
# x'' = F(x) - kd x' of eqs 9-10, F = F_a + F_r of eqs 6-7 (eq 26-27 is the same system in polar form).
# The disc robot (R = 0.2 m) is its centre point with the discs grown by R (`grown`: d of eq 4 and
# min_clearance are then measured from the robot's rim), the same U as trap_critical_points.yaml.
# Start as the heading robots, 1.8 m before the pair, on the line through the gap, and perturbed:
# y0 in [-0.1, 0.1] m and a lateral start velocity vy0 in [-0.1, 0.1] m/s (20 draws, sweep seed 1). No
# stochastic force: eq 9 has none (heading_noise acts on a heading rate, which the point mass has not).
# Gains: xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m (Figs 3-4), kd = 1 /s. t_final 40 s: a trapped run
# has reached the sink (Re mu = -0.5 /s) within 1e-6 m by then.
extends: _trap_scene.yaml
description: Khatib PFM (damped point mass, eqs 6-10) in the two-disc trap scene, 20 perturbed starts.
plant: {type: point_mass_2d, mass: 1.0, damping: 1.0}
obstacles:
  - name: upper
    shape: {type: grown, shape: {type: circle, center: [0.0, 0.25], radius: 0.1}, by: 0.2}
  - name: lower
    shape: {type: grown, shape: {type: circle, center: [0.0, -0.25], radius: 0.1}, by: 0.2}
initial: {x: -1.8, y: 0.0, vx: 0.0, vy: 0.0}
sim: {t_final: 40.0}
sweep:
  random:
    n: 20
    seed: 1
    parameters:
      initial.y: {low: -0.1, high: 0.1}
      initial.vy: {low: -0.1, high: 0.1}
controller:
  terms:
    - {type: khatib_attractive, name: attractive, xi: 1.0}
    - {type: khatib_repulsive, name: repulsive, eta: 0.02, d0: 0.5}
figures:
  - type: trajectories
    id: trap_comparison
    caption: "Trap scene (two discs, the target behind the gap; Khatib's U has a minimum in front of it): the damped point mass of eqs 9-10, PFM eq 14 on the heading robot and NLAD, 20 perturbed starts each."
    runs: {"PFM point mass (eqs 9-10)": attractor_dynamics/trap_point_mass, "PFM eq 14 + eq 27": attractor_dynamics/trap_pfm_linear,
           "NLAD (eqs 18-24)": attractor_dynamics/trap_nlad}
    rim_clearance_runs: [attractor_dynamics/trap_point_mass]
expect:
  - {kind: paper, figure: trap_comparison, metric: final_state.x, op: approx, abs: 1.0e-3, over: rate, min_rate: 0.05,
     value_from: {run: attractor_dynamics/trap_critical_points, metric: spurious_minimum.x},
     quote: "However, the summation of the contributions from target and obstacles, may result in a minimum other than the target's position.",
     claim: "The PFM point mass (eqs 9-10) is trapped at rest at the spurious minimum of U (final x within 1 mm of it) from perturbed starts",
     note: "The paper gives no rate; the claim is that trapping occurs (>= 1 of 20). Measured: 16/20 end at the minimum (-0.463, 0); the 4 that escape (vy0 = -0.092, -0.088, 0.055, 0.096 m/s; 5 other starts with |vy0| >= 0.055 m/s are trapped) slip round a disc and reach the target in 9.8-10.9 s."}
  - {kind: paper, figure: trap_comparison, metric: final_goal_error, op: ge, value: 1.0, over: rate, min_rate: 0.05,
     quote: "its most documented limitation - the existence of a local minimum",
     claim: "A trapped PFM run ends >= 1 m from the target (on the near side of the pair), never reaching it",
     note: "Measured 16/20 at 1.663 m = the distance from the minimum to the target."}
  - {kind: check, figure: trap_comparison, metric: collided, op: eq, value: false, over: rate, min_rate: 1.0,
     claim: "The PFM point mass never touches a disc (U_r -> infinity at the grown surface)",
     note: "Eq 4's barrier; measured rim clearance >= 0.080 m."}
  # The work through RK4's stages (pfnav/analysis/energy.py) makes the balance RK4's own error; measured
  # max 0.0094 of the tolerance over the 20 starts (with the trapezoid rule on the samples it was 3.4: the
  # contact-free but fast swings past the discs were not resolved by record_dt).
  - {kind: check, metric: energy_balance, op: le, value: 1.0, over: all, claim: "work-energy balance on every start (E from the bodies' velocities, independent of the plant's mass matrix; RK4 tolerance)", note: "physics, not the paper (pfnav/analysis/energy.py): a dropped or wrong term of eqs 9-10 (mass, damping) breaks it"}

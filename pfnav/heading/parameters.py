"""NLAD / PFM heading parameters the paper does not give: what is fitted, what is chosen, what is measured.

Derivation and measurements (also in ``PARAMETERS.md`` next to this file; units m, s, rad)
=========================================================================================

Setting. Fig-2 scenario (see :mod:`pfnav.heading.fields`): the robot (radius R) faces a disc obstacle of
radius 0.1 m at rim distance d, the target lies straight behind it, psi_t = 0. Sensor i (direction
theta_i on the robot, cone dtheta) reads the distance along the cone ray nearest the obstacle and puts a
virtual obstacle at psi_i = phi + theta_i (eq 18), frozen at the pose while f(phi) is scanned:

    f(phi) = -lambda_t sin(phi) + sum_i lambda_i S_sigma_i(phi - theta_i),  lambda_i = beta1 exp(-d_i/beta2)
    S_sigma(x) = sum_k x_k exp(-x_k^2 / (2 sigma^2)), x_k = wrap(x) + 2 pi k,   sigma_i = atan(tan(dtheta/2)
    + R/(R + d_i))                                                                  (eqs 18-20, 22)

S_sigma is eq 18 made 2 pi-periodic by its images (a smooth field on the circle; see ``forcelet``).

A. The default (pfnav's NLAD everywhere)
----------------------------------------
* Chosen, round: lambda_t = 1 /s (sets the time unit: fixed points depend on beta1/lambda_t only),
  beta2 = 0.2 m, R = 0.2 m.
* FITTED to the paper's 65 cm: beta1 = lambda_t exp(0.65/beta2) = e^3.25 = 25.79 /s. At 65 cm only the
  central sensor sees the disc (a side sensor at 36 deg needs d < 0.339 m), so f'(0) = -lambda_t +
  beta1 exp(-d/beta2) and the pitchfork sits at d* = beta2 ln(beta1/lambda_t) = 0.65 m (the printed
  "gamma* = -beta2 exp(-lambda_t/beta1)" is garbled). Supercritical: f = (lambda - lambda_t) phi +
  (lambda_t/6 - lambda/(2 sigma^2)) phi^3 + ..., the cubic coefficient is < 0 at lambda = lambda_t.
  Claims on the 65 cm are therefore checks.
* SELECTED, not fitted to the 20 cm (no equation is solved for it, but the layout was picked from a
  family of candidates, so the 20 cm claim is a check): the sensor ring, "n low-level distance sensors":
  10 sensors 36 deg apart, cones dtheta = 54 deg = 1.5 x the spacing (every direction seen by one or two
  sensors). The family "n evenly spaced sensors, cone 1.25 / 1.5 / 1.75 x spacing", n = 6 ... 16
  (fig5_sweep_sensors.yaml), puts the near transition anywhere in 0.105 ... 0.466 m, or nowhere (4 of 15
  have no near regime); 4 of 15 land within 2.5 cm of 20 cm (6 x 1.5: 0.207, 8 x 1.5: 0.213, 10 x 1.5:
  0.191, 12 x 1.75: 0.180 m). With the selected ring, the cone alone moves it from 0.143 m (48 deg) to
  0.238 m (60 deg). Mechanism: below 0.339 m the two sensors at +-36 deg also see the disc; their
  forcelets plus the central one's widening tails (eq 20) push the two side attractors to the back, where
  they merge into one attractor at pi (a pitchfork at pi, read with d increasing). With THIS ring and
  these gains a thin pole (radius 0) is seen by the central sensor only and has no near regime; that is a
  property of the parameter set, not of NLAD: an independent parameter set (beta2 = 6 cm,
  beta1 = 5e4 /s, cones of 30 deg) meets both transitions with a thin pole (issue 21's review; see
  configs/attractor_dynamics/README.md for pfnav's own run of it).
* Measured (fig5_nlad.yaml, 1 mm grid, thresholds bisected on the counts to 1 um): exactly two
  transitions, 1+1 -> 2+2 at 0.6500 m (supercritical, branch offset ~ (d* - d)^0.501) and 2+2 -> 1+1 at
  0.1905 m (f'(pi) = 0 at 0.190512 m by brentq); the near regime's attractor is pi. Fixed points
  (phi rad, f' 1/s): 0.8 m: A 0 (-0.53), R pi (+1.00); 0.6 m: A +-0.496 (-0.48), R 0 (+0.28), R pi;
  0.5 m: A +-0.895 (-1.30), R 0 (+1.12); 0.3 m: A +-2.166 (-1.60), R 0 (+6.08), R pi (+0.77); 0.15 m:
  A pi (-0.72), R 0 (+17.5). The side sensors switch on at 0.339 m, where the attractor branches jump
  (from +-80 to +-110 deg; the counts do not change).
* Robustness (fig5_sweep_*.yaml, one value varied, 5 mm grid; near / far transition in m):
  dtheta 36, 42: only 1+1 > 2+2 (no near regime); 48: 0.143; 54: 0.191; 60: 0.238 (far 0.657, not a
  smooth pitchfork: side sensors switch on there); 66: 0.284; 72: 0.327 -> 20 +- 2.5 cm at 54 deg only.
  beta2 0.10 ... 0.30: three regimes always, far 0.335 ... 0.975 (= 3.25 beta2), near 0.134 ... 0.222.
  R 0.10 ... 0.30: three regimes always, near 0.130, 0.166, 0.191, 0.207, 0.214.
  beta1/lambda_t e^2.75 ... e^3.75: three regimes always, far 0.55 ... 0.75, near 0.153 ... 0.228.
  Layouts n = 6 ... 16 x cone 1.25 ... 1.75 spacing: three regimes in 11 of 15; near 0.10 ... 0.47 m.
  The paper's picture (1+1, 2+2, 1+1 with a supercritical pitchfork) is robust; its 20 cm is not: it
  is a property of the cone and the robot size, which the paper does not give.

B. Eq 25. lambda_t << beta1 holds (ratio 25.8). c1, c2 are not given: with "<<" read as a factor 10,
   c1 >= 10 /s and c2 >= 258 /s (see ``check_relaxation_hierarchy``).

C. Documented alternative: four wide cones, both thresholds fitted (the earlier default)
------------------------------------------------------------------------------------------
Four sensors at 0, +-90, 180 deg, a thin pole seen by the central one only, virtual obstacle at the
obstacle's bearing (``virtual_direction: bearing``; with one wide central cone the axis variant has no
left/right information and the robot drives into a head-on obstacle). Then f'(pi) = lambda_t +
lambda(d) S'_sigma(pi), S'_sigma(pi) = 2 (1 - pi^2/sigma^2) exp(-pi^2/(2 sigma^2)), and putting its zero
at 20 cm needs sigma(0.2) = 0.9761 rad, i.e. tan(dtheta/2) = 1.4784 - 0.5: dtheta = 88.7515 deg
(``derive_dtheta``; 88.75 deg gives 0.19999 m, 90 deg 0.207 m). Both thresholds are then fitted.

D. Choices where the paper is silent. (a) Periodic images: wrapping eq 18 literally to (-pi, pi] leaves
   a jump of 2 lambda pi exp(-pi^2/(2 sigma^2)) at psi_1 + pi, a + to - sign change (a spurious jump
   attractor between two repellers); with the four-cone parameters the counts become 1+1 (d > 0.965),
   2+2, 3+3 (0.232 < d < 0.65), 1+1: not the paper's. (b) The obstacle: a disc of 0.1 m (a wall or a
   larger disc is seen by more sensors and shifts both transitions).

PFM (Figs 3, 4): xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m, target 0.5 m behind the obstacle surface,
k = 1. F = F_a + F_r points to the target for d > 0.241 m and away from the obstacle below (where U has
its local minimum on the line; in the plane it is a saddle, khatib_critical_points.yaml); eq 14 keeps one
attractor (psi_F) and eq 15 one attractor + one repeller at every distance.

E. Three Fig-2 geometries, not one (the paper gives none): the same disc (r = 0.1 m at the origin) with
   the target 0.5 m behind its surface in the Fig 3-4 snapshots (target_gap), 0.6 m behind it in
   khatib_critical_points.yaml (goal (0.7, 0): just outside d0, so U is smooth at the goal) and 1.4 m
   behind it in the time simulations (_fig2_scene.yaml, goal (1.5, 0)). The trap scene
   (_trap_scene.yaml: two discs, target 1.1 m behind the gap) is a fourth, built to have a true minimum.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .fields import NLADParams, PFMFig2Params, nlad_fig2_terms

LAMBDA_T = 1.0  # 1/s
BETA2 = 0.2  # m
ROBOT_RADIUS = 0.2  # m
D_PITCHFORK = 0.65  # m, paper (Fig 5)
D_BACK = 0.20  # m, paper (Fig 5)
BETA1 = LAMBDA_T * float(np.exp(D_PITCHFORK / BETA2))  # 25.79 /s
# Default layout (not fitted to the back transition): 10 sensors 36 deg apart, cones 1.5 x the spacing.
SENSOR_COUNT = 10
DTHETA = float(np.deg2rad(54.0))  # rad
SENSOR_ANGLES = tuple(float(a) for a in np.deg2rad(np.arange(SENSOR_COUNT) * 360.0 / SENSOR_COUNT))
# Documented alternative (the earlier default): four wide cones, dtheta fitted to the 20 cm back transition.
FOUR_CONES_DTHETA = float(np.deg2rad(88.75))  # rad (exact solution 88.7515 deg)
FOUR_CONES_ANGLES = (0.0, np.pi / 2, np.pi, -np.pi / 2)

PAPER_NLAD = NLADParams(beta1=BETA1, beta2=BETA2, lambda_t=LAMBDA_T, dtheta=DTHETA,
                        robot_radius=ROBOT_RADIUS, sensor_angles=SENSOR_ANGLES)
FOUR_CONES_NLAD = NLADParams(beta1=BETA1, beta2=BETA2, lambda_t=LAMBDA_T, dtheta=FOUR_CONES_DTHETA,
                             robot_radius=ROBOT_RADIUS, sensor_angles=FOUR_CONES_ANGLES)
PAPER_PFM = PFMFig2Params(xi=1.0, eta=0.02, d0=0.5, target_gap=0.5, k=1.0)


def pitchfork_distance(beta1: float, beta2: float, lambda_t: float) -> float:
    """d* = beta2 ln(beta1 / lambda_t): where f'(psi_t) = -lambda_t + beta1 exp(-d/beta2) changes sign."""
    return float(beta2 * np.log(beta1 / lambda_t))


def back_tail_slope(sigma: float) -> float:
    """S'_sigma(pi): derivative at the back of the periodised unit forcelet (images |k| <= 3)."""
    x = np.pi * (2 * np.arange(-4, 4) + 1)
    return float(np.sum((1 - x**2 / sigma**2) * np.exp(-(x**2) / (2 * sigma**2))))


def slope_at(p: NLADParams, d: float, phi: float, obstacle_radius: float = 0.0, step: float = 1e-6) -> float:
    """f'(phi) of the Fig-2 NLAD field at distance d (central difference; any layout / obstacle)."""
    hi = nlad_fig2_terms(phi + step, d, p, obstacle_radius).total
    lo = nlad_fig2_terms(phi - step, d, p, obstacle_radius).total
    return float((hi - lo) / (2 * step))


def back_transition_distance(p: NLADParams, obstacle_radius: float = 0.0, lo: float = 1e-3,
                             hi: float = 5.0) -> float:
    """d_b where f'(pi) changes sign (the back pitchfork); nan if it does not within [lo, hi]."""
    from scipy.optimize import brentq

    g = lambda d: slope_at(p, d, np.pi, obstacle_radius)  # noqa: E731
    if g(lo) * g(hi) > 0:
        return float("nan")
    return float(brentq(g, lo, hi, xtol=1e-12))


def derive_dtheta(d_back: float, lambda_t: float, beta1: float, beta2: float, robot_radius: float) -> float:
    """Sensitivity angle dtheta (rad) putting the back pitchfork (single central sensor) at ``d_back``."""
    from scipy.optimize import brentq

    ratio = beta1 * np.exp(-d_back / beta2) / lambda_t
    sigma = brentq(lambda s: 1.0 + ratio * back_tail_slope(s), 0.3, np.pi / 2 - 1e-9, xtol=1e-14)
    t = np.tan(sigma) - robot_radius / (robot_radius + d_back)
    if t <= 0:
        raise ValueError("no sensitivity angle puts the back pitchfork there: sigma(d_back) too small")
    return float(2 * np.arctan(t))


def derive_parameters(d_pitchfork: float = D_PITCHFORK, d_back: float = D_BACK, lambda_t: float = LAMBDA_T,
                      beta2: float = BETA2, robot_radius: float = ROBOT_RADIUS,
                      sensor_angles: tuple[float, ...] = FOUR_CONES_ANGLES) -> NLADParams:
    """The four-cone derivation above as a function (unrounded beta1 and dtheta)."""
    beta1 = lambda_t * float(np.exp(d_pitchfork / beta2))
    dtheta = derive_dtheta(d_back, lambda_t, beta1, beta2, robot_radius)
    return dataclasses.replace(FOUR_CONES_NLAD, beta1=beta1, beta2=beta2, lambda_t=lambda_t, dtheta=dtheta,
                               robot_radius=robot_radius, sensor_angles=tuple(sensor_angles))

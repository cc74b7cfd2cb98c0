"""NLAD / PFM heading parameters the paper does not give, derived from its Fig-5 thresholds.

Derivation (also in ``PARAMETERS.md`` next to this file; units m, s, rad)
=======================================================================

Setting. Fig-2 scenario (see :mod:`pfnav.heading.fields`): the robot faces the obstacle at rim distance d,
the target lies straight behind it, psi_t = 0. Four sensors at theta = 0, +90, 180, -90 deg, each with a
cone of dtheta = 88.75 deg (nearly contiguous, 1.25 deg blind gaps at +-45 and +-135 deg). A thin pole
(in fact any disc of radius < 0.75 m, for d >= 0.1 m) straight ahead lies only in the central cone, so
there is one virtual obstacle, psi_1 = psi_t = 0 at d_1 = d, exactly the setting of the paper's formula:

    f(phi) = -lambda_t sin(phi) + lambda(d) S_sigma(phi),  lambda(d) = beta1 exp(-d/beta2)   (eqs 19, 22)
    S_sigma(phi) = sum_k x_k exp(-x_k^2 / (2 sigma^2)),  x_k = wrap(phi) + 2 pi k             (eq 18)
    sigma(d) = atan(tan(dtheta/2) + R/(R + d))                                                 (eq 20)

S_sigma is eq 18 made 2 pi-periodic by its images (a smooth field on the circle; see ``forcelet``).

1. Symmetry: f is odd about phi = 0 and about phi = pi, so 0 (obstacle = target direction) and pi (back)
   are fixed points at every distance and all others come in +- pairs. The number of fixed points can
   only change by symmetric pitchforks at 0 or at pi (or by pairs of saddle-nodes).

2. Pitchfork at 0 (65 cm). f'(0) = -lambda_t + lambda(d) S'_sigma(0), S'_sigma(0) = 1 up to images
   of relative size < 1e-6. So f'(0) = -lambda_t + beta1 exp(-d/beta2): far away the target term wins and
   phi = 0 is an attractor; the slope changes sign where the repulsion rate equals the attraction rate,
       d* = beta2 ln(beta1 / lambda_t)
   (the printed "gamma* = -beta2 exp(-lambda_t/beta1)" is garbled). Expanding, f = (lambda - lambda_t) phi
   + (lambda_t/6 - lambda/(2 sigma^2)) phi^3 + ...; at lambda = lambda_t the cubic coefficient is
   lambda_t (1/6 - 1/(2 sigma^2)) < 0 (sigma < sqrt 3): supercritical, as d decreases through d* the
   attractor at 0 becomes a repeller and hands over to two attractors +-phi_a (turn left / right).

3. Pitchfork at pi (20 cm). f'(pi) = +lambda_t + lambda(d) S'_sigma(pi), with
   S'_sigma(pi) = 2 (1 - pi^2/sigma^2) exp(-pi^2/(2 sigma^2)) < 0 (plus negligible images): the two tails
   of the obstacle forcelet reach the back from both sides and both push the heading toward pi. The
   target's repeller at the back survives while lambda_t > 2 lambda(d) (pi^2/sigma^2 - 1) exp(-pi^2/(2
   sigma^2)). As the robot approaches, lambda grows (eq 19) and sigma widens (eq 20: 50.5 deg at 65 cm,
   55.9 deg at 20 cm, 58.7 deg at 10 cm), so the tail at the back grows much faster than lambda alone.
   At d_b the back turns into an attractor and absorbs the two side attractors (a supercritical pitchfork
   at pi, read with d increasing): 1 attractor (turn back, pi) + 1 repeller (the obstacle, 0) below d_b.
   Nothing else happens in between, so the counts are 1+1 (d > d*), 2+2 (d_b < d < d*), 1+1 (d < d_b).

4. Numbers. lambda_t = 1 /s (sets the time unit: fixed points are unchanged if lambda_t and beta1 are
   scaled together), beta2 = 0.2 m and R = 0.2 m (round). From d* = 0.65 m:
       beta1 = lambda_t exp(d*/beta2) = e^3.25 = 25.79 /s.
   From d_b = 0.20 m: lambda(0.2)/lambda_t = e^((0.65 - 0.2)/0.2) = e^2.25 = 9.488, so the back condition
   needs (pi^2/sigma^2 - 1) exp(-pi^2/(2 sigma^2)) = 1/(2 * 9.488) = 0.0527, i.e. sigma(0.2) = 0.9761 rad
   (55.93 deg), tan(dtheta/2) = tan(0.9761) - R/(R + 0.2) = 1.4784 - 0.5 = 0.9784,
       dtheta = 88.7515 deg, rounded to 88.75 deg (d_b = 0.19999 m; 90 deg would give 0.207 m).
   lambda(d) = 15.6 /s at 0.1 m, 9.49 at 0.2 m, 1.00 at 0.65 m.

5. Eq 25. lambda_t << beta1 holds (ratio 25.8). c1, c2 are not given: with "<<" read as a factor 10,
   c1 >= 10 /s and c2 >= 258 /s (see ``check_relaxation_hierarchy``).

6. Choices where the paper is silent. (a) Periodic images: wrapping eq 18 literally to (-pi, pi] leaves a
   jump of 2 lambda pi exp(-pi^2/(2 sigma^2)) at psi_1 + pi = the target repeller; it is a + to - sign
   change (a spurious jump attractor between two repellers), which with these parameters gives
   1+1 (d > 0.965), 2+2 (0.65 < d < 0.964), 3+3 (0.232 < d < 0.65), 1+1 (d < 0.231): not the paper's
   counts. (b) Sensor layout: overlapping cones (or a wall instead of a pole) let side sensors see the
   obstacle, which adds to f'(0) and shifts d* (a wall: transitions at 0.62 and 0.41 m).

Measured with :func:`pfnav.analysis.fixed_points.fixed_points_on_grid` (n_grid 2048-4096, thin pole):
d grid 0.100 ... 1.500 m step 1 mm: exactly two transitions, (1,1) -> (2,2) between 0.199 and 0.200 m and
(2,2) -> (1,1) between 0.649 and 0.650 m; refined on 1e-5 m grids: pitchfork in (0.64999, 0.65000],
back transition in (0.19999, 0.20000] (f'(pi) = 0 at 0.199992 m by brentq). Fixed points (phi rad, f'):
0.8 m: A 0 (-0.53), R pi (+0.98); 0.64 m: A +-0.325 (-0.098), R 0 (+0.051), R pi; 0.5 m: A +-1.309
(-1.08), R 0 (+1.12), R pi (+0.89); 0.3 m: A +-2.222 (-1.04), R 0 (+4.75), R pi (+0.55); 0.15 m:
A pi (-0.53), R 0 (+11.2).

PFM (Figs 3, 4): xi = 1 /s^2, eta = 0.02 m^3/s^2, d0 = 0.5 m, target 0.5 m behind the obstacle surface,
k = 1. F = F_a + F_r points to the target for d > 0.241 m and away from the obstacle below (where U has
its local minimum on the line); eq 14 keeps one attractor (psi_F) and eq 15 one attractor + one repeller
at every distance.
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
DTHETA = float(np.deg2rad(88.75))  # rad (exact solution 88.7515 deg)
SENSOR_ANGLES = (0.0, np.pi / 2, np.pi, -np.pi / 2)  # rad, relative to the heading

PAPER_NLAD = NLADParams(beta1=BETA1, beta2=BETA2, lambda_t=LAMBDA_T, dtheta=DTHETA,
                        robot_radius=ROBOT_RADIUS, sensor_angles=SENSOR_ANGLES)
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
                      sensor_angles: tuple[float, ...] = SENSOR_ANGLES) -> NLADParams:
    """The derivation above as a function (unrounded beta1 and dtheta)."""
    beta1 = lambda_t * float(np.exp(d_pitchfork / beta2))
    dtheta = derive_dtheta(d_back, lambda_t, beta1, beta2, robot_radius)
    return dataclasses.replace(PAPER_NLAD, beta1=beta1, beta2=beta2, lambda_t=lambda_t, dtheta=dtheta,
                               robot_radius=robot_radius, sensor_angles=tuple(sensor_angles))

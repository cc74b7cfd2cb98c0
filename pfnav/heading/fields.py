"""Heading-rate fields f(phi) of the attractor_dynamics paper (PFM eqs 14-15, 26-31; NLAD eqs 16-25).

Conventions (whole module)
--------------------------
* Angles in radians, world frame; ``phi`` is the heading, any shape. Distances in metres, rates in 1/s.
* Parameter arrays align with the *leading* axes of ``phi`` (batch first): with ``phi`` of shape (B, K)
  (B parameter sets x K headings) pass parameters of shape (B,) or (B, 1); with ``phi`` of shape (B,) a
  (B,) parameter pairs element-wise (one heading per parameter set). Scalars broadcast everywhere.
  Per-sensor arrays carry one extra *trailing* axis of length n (the sensors).
* Every field returns :class:`HeadingTerms` ``(target, obstacle, total)`` so that Fig 6 can plot the three.
* Angle differences are wrapped to (-pi, pi]. Consequences on the circle, where the paper is silent:
  eq 14/30 is discontinuous at psi_F + pi (a jump of 2 k pi, a sign change - to +, i.e. a jump *repeller*);
  eq 18 is made 2 pi-periodic by summing its images (``periodic="images"``, default: smooth, exactly 0 at
  psi_i + pi) or by wrapping only (``periodic="principal"``: jump of 2 lambda_i pi exp(-pi^2/2sigma_i^2)).

Fig-2 scenario (obstacle straight ahead, target straight behind it)
-------------------------------------------------------------------
The robot (radius R) sits at distance ``d`` (rim to obstacle surface) from the obstacle, facing it; the
target direction is psi_t = ``heading`` (default 0). As in the paper (gamma = gamma(x), the bifurcation
parameters depend on the *position* only), the sensor readings are a snapshot taken at that pose and are
frozen while f is scanned over phi: sensor i points at psi_i = heading + theta_i and its virtual obstacle
sits there (eq 18) at its reading d_i. The obstacle is a disc of radius ``obstacle_radius`` centred
straight ahead (0 = thin pole, ``inf`` = a wall perpendicular to the heading). Sensor i reads the distance
along the ray of its cone [theta_i - dtheta/2, theta_i + dtheta/2] closest to the obstacle direction,
rays cast from the robot centre, reading = ray length - R; ``inf`` (no virtual obstacle) when no ray of
the cone hits or the reading exceeds ``max_range``. With a thin pole and cones not overlapping the
heading except the central one, only the central sensor (theta = 0) sees it and d_1 = d, the setting of
the paper's pitchfork formula.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from pfnav.arrays import namespace

TWO_PI = 2.0 * np.pi
IMAGES = TWO_PI * np.arange(-2, 3)  # 2 pi k, |k| <= 2: the periodic images of eq 18


class HeadingTerms(NamedTuple):
    """Target contribution, obstacle contribution and their sum, each shaped like the broadcast phi."""

    target: np.ndarray
    obstacle: np.ndarray
    total: np.ndarray


def wrap_angle(x):
    """Wrap angles to (-pi, pi]."""
    xp = namespace(x)
    return np.pi - xp.mod(np.pi - xp.asarray(x, dtype=float), TWO_PI)


def _align(a, ndim: int, trailing: int = 0) -> np.ndarray:
    """Reshape ``a`` batch-first so that it broadcasts against an array with ``ndim`` axes (+ trailing)."""
    a = namespace(a).asarray(a, dtype=float)
    nb = a.ndim - trailing
    if a.ndim == 0 or nb >= ndim:
        return a
    return a.reshape(a.shape[:nb] + (1,) * (ndim - nb) + a.shape[nb:])


# ----------------------------------------------------------------------------------------------- NLAD
@dataclass(frozen=True)
class NLADParams:
    """NLAD heading dynamics parameters (eqs 19, 20, 22); values in :mod:`pfnav.heading.parameters`."""

    beta1: float  # 1/s, maximal repulsion strength (eq 19)
    beta2: float  # m, decay length of the repulsion with distance (eq 19)
    lambda_t: float  # 1/s, target attraction strength (eq 22)
    dtheta: float  # rad, sensitivity angle of each sensor (eq 20)
    robot_radius: float  # m, R of eq 20
    sensor_angles: tuple[float, ...]  # rad, sensor directions relative to the heading
    periodic: str = "images"  # how eq 18 lives on the circle: "images" | "principal"
    virtual_direction: str = "axis"  # psi_i: sensor axis (eq 18) | "bearing" (the cone ray that hit)
    # ablations (issue 18; nlad_heading declares them): False / -1 breaks the ingredient
    sigma_robot_term: bool = True  # eq 20's R / (R + d_i); False: sigma_i = dtheta / 2
    distance_decay: bool = True  # eq 19's exp(-d_i / beta2); False: lambda_i = beta1 for every seen obstacle
    obstacle_sign: float = 1.0  # eq 18's sign (+1 repels); -1: the virtual obstacles attract


def nlad_lambda(d, beta1: float, beta2: float):
    """Eq 19: lambda_i = beta1 exp(-d_i / beta2); 0 for d_i = inf (nothing detected)."""
    xp = namespace(d, beta1, beta2)
    return beta1 * xp.exp(-xp.asarray(d, dtype=float) / beta2)


def nlad_sigma(d, dtheta: float, robot_radius: float):
    """Eq 20: sigma_i = atan(tan(dtheta/2) + R / (R + d_i))."""
    xp = namespace(d)
    return xp.arctan(np.tan(dtheta / 2.0) + robot_radius / (robot_radius + xp.asarray(d, dtype=float)))


def forcelet(phi, psi, lam, sigma, periodic: str = "images"):
    """Eq 18: lambda (phi - psi) exp(-(phi - psi)^2 / (2 sigma^2)), with phi - psi wrapped to (-pi, pi].

    ``periodic="images"`` adds the 2 pi k images (|k| <= 2, exact in double precision since sigma < pi/2
    by eq 20): smooth and 2 pi-periodic, the negative derivative of the periodised Lyapunov term
    lambda sigma^2 exp(-x^2 / (2 sigma^2)) of section 3.2. "principal" keeps eq 18 literally on
    (-pi, pi] and has a jump at psi + pi. All arguments broadcast (numpy rules).
    """
    xp = namespace(phi, psi, lam, sigma)
    delta = wrap_angle(xp.asarray(phi, dtype=float) - psi)
    two_s2 = 2.0 * xp.asarray(sigma, dtype=float) ** 2
    if periodic == "principal":
        shape = delta * xp.exp(-(delta**2) / two_s2)
    elif periodic == "images":
        x = delta[..., None] + IMAGES  # trailing axis: the images k = -2..2
        shape = xp.sum(x * xp.exp(-(x**2) / two_s2[..., None]), axis=-1)
    else:
        raise ValueError(f"periodic must be 'images' or 'principal', not {periodic!r}")
    return lam * shape


def nlad_target(phi, psi_t, lambda_t: float):
    """Eq 22: f_tar = -lambda_t sin(phi - psi_t)."""
    xp = namespace(phi, psi_t, lambda_t)
    return -lambda_t * xp.sin(xp.asarray(phi, dtype=float) - psi_t)


def nlad_terms(phi, psi_t, psi_obs, d_obs, p: NLADParams) -> HeadingTerms:
    """Eq 23 without f_stoch: f = f_tar (22) + sum_i f_obs,i (18, 21).

    ``psi_obs`` and ``d_obs``: virtual-obstacle directions and readings with a trailing sensor axis (n,);
    ``d_obs = inf`` switches a sensor off. ``psi_t``: target direction (batch array or scalar).
    """
    xp = namespace(phi, psi_t, psi_obs, d_obs, p.beta1, p.beta2, p.lambda_t)
    phi = xp.asarray(phi, dtype=float)
    target = nlad_target(phi, _align(psi_t, phi.ndim), p.lambda_t)
    psi_i = _align(psi_obs, phi.ndim, trailing=1)
    d_i = _align(d_obs, phi.ndim, trailing=1)
    lam = nlad_lambda(d_i, p.beta1, p.beta2) if p.distance_decay else xp.where(xp.isfinite(d_i), p.beta1, 0.0)
    sig = nlad_sigma(xp.where(xp.isfinite(d_i), d_i, 0.0), p.dtheta, p.robot_radius)
    if not p.sigma_robot_term:
        sig = xp.full_like(sig, p.dtheta / 2.0)
    obstacle = p.obstacle_sign * forcelet(phi[..., None], psi_i, lam, sig, p.periodic).sum(axis=-1)
    return HeadingTerms(target, obstacle, target + obstacle)


def fig2_readings(d, p: NLADParams, obstacle_radius: float = 0.0, max_range: float = np.inf,
                  with_rays: bool = False):
    """Sensor readings (shape d.shape + (n,), metres, inf = nothing seen) in the Fig-2 scenario.

    Geometry in the module docstring: obstacle straight ahead at rim distance ``d``; disc of radius
    ``obstacle_radius`` (0: thin pole) or ``inf`` (wall perpendicular to the heading). ``with_rays``: also
    the direction (relative to the heading) of the cone ray that gave each reading (the "bearing").
    """
    d = np.asarray(d, dtype=float)[..., None]
    theta = wrap_angle(np.asarray(p.sensor_angles, dtype=float))
    half = p.dtheta / 2.0
    beta = np.where(np.abs(theta) <= half, 0.0, theta - np.sign(theta) * half)  # cone ray closest to 0
    beta = np.broadcast_to(beta, d.shape[:-1] + theta.shape)
    R, r = p.robot_radius, float(obstacle_radius)
    cos_b = np.cos(beta)
    with np.errstate(invalid="ignore", divide="ignore"):
        if np.isinf(r):
            ray = np.where(cos_b > 1e-12, (R + d) / cos_b, np.inf)
        else:
            dist = R + d + r  # robot centre to disc centre
            disc = r**2 - (dist * np.sin(beta)) ** 2
            hit = (disc >= 0.0) & (cos_b > 0.0)
            ray = np.where(hit, dist * cos_b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
    reading = ray - R
    reading = np.where(reading <= max_range, reading, np.inf)
    return (reading, beta) if with_rays else reading


def nlad_fig2_terms(phi, d, p: NLADParams, obstacle_radius: float = 0.0, heading: float = 0.0,
                    max_range: float = np.inf) -> HeadingTerms:
    """NLAD field in the Fig-2 scenario at obstacle distance ``d`` (m); target direction = ``heading``."""
    phi = np.asarray(phi, dtype=float)
    d_i, ray = fig2_readings(_align(d, phi.ndim), p, obstacle_radius, max_range, with_rays=True)
    psi_i = heading + (ray if p.virtual_direction == "bearing" else np.asarray(p.sensor_angles, dtype=float))
    return nlad_terms(phi, heading, psi_i, d_i, p)


def nlad_fig2_field(p: NLADParams, obstacle_radius: float = 0.0, heading: float = 0.0,
                    max_range: float = np.inf) -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    """``field(phi, d) -> total f`` for :func:`pfnav.analysis.fixed_points.fixed_points_on_grid`.

    Same values as :func:`nlad_fig2_terms`; a call at one distance (the finder's scalar refinement) reuses
    the virtual obstacles of the previous call at that distance and keeps only the sensors that see it.
    """
    last: dict = {}

    def field(phi, d):
        d = np.asarray(d, dtype=float)
        if d.size != 1:
            return nlad_fig2_terms(phi, d, p, obstacle_radius, heading, max_range).total
        key = float(d.ravel()[0])
        if last.get("d") != key:
            d_i, ray = fig2_readings(np.array([key]), p, obstacle_radius, max_range, with_rays=True)
            seen = np.isfinite(d_i[0])
            psi = heading + (ray[0] if p.virtual_direction == "bearing" else np.asarray(p.sensor_angles))
            last.update(d=key, psi=psi[seen], d_i=d_i[0][seen])
        phi = np.asarray(phi, dtype=float)
        return nlad_terms(phi, heading, last["psi"], last["d_i"], p).total.reshape(np.broadcast(phi, d).shape)

    return field


# ------------------------------------------------------------------------------------------------ PFM
@dataclass(frozen=True)
class PFMFig2Params:
    """Khatib potentials (eqs 4-7) on the Fig-2 line and the heading gain k of eqs 14/15."""

    xi: float = 1.0  # 1/s^2, attractive gain (eq 5)
    eta: float = 0.02  # m^3/s^2, repulsive gain (eq 4)
    d0: float = 0.5  # m, influence distance of the repulsion (eq 4)
    target_gap: float = 0.5  # m, target this far behind the obstacle surface
    k: float = 1.0  # 1/s (eq 14) or s/m (eq 15, multiplied by |F|)


def khatib_fig2_forces(d, p: PFMFig2Params) -> tuple[np.ndarray, np.ndarray]:
    """(F_a, F_r), each d.shape + (2,): eq 7 toward the target (+x), eq 6 away from the obstacle (-x)."""
    d = np.asarray(d, dtype=float)
    fa = p.xi * (d + p.target_gap)
    with np.errstate(divide="ignore"):
        fr = np.where(d < p.d0, p.eta * (1.0 / d - 1.0 / p.d0) / d**2, 0.0)
    zero = np.zeros_like(d)
    return np.stack([fa, zero], axis=-1), np.stack([-fr, zero], axis=-1)


def _polar(f, ndim: int):
    f = np.asarray(f, dtype=float)
    fx, fy = _align(f[..., 0], ndim), _align(f[..., 1], ndim)
    return np.hypot(fx, fy), np.arctan2(fy, fx)


def pfm_linear_terms(phi, f_att, f_rep, k: float) -> HeadingTerms:
    """Eq 14 (= eq 30): total = -k wrap(phi - psi_F), psi_F the direction of F = F_a + F_r.

    Eq 14 is not additive; ``target`` is the same law with F_a alone and ``obstacle = total - target``.
    """
    phi = np.asarray(phi, dtype=float)
    mag, psi_f = _polar(np.asarray(f_att, dtype=float) + np.asarray(f_rep, dtype=float), phi.ndim)
    mag_a, psi_a = _polar(f_att, phi.ndim)
    # psi_F is undefined where F = 0: no direction to follow, no heading rate
    total = np.where(mag > 0, -k * wrap_angle(phi - psi_f), 0.0)
    target = np.where(mag_a > 0, -k * wrap_angle(phi - psi_a), 0.0)
    return HeadingTerms(target, total - target, total)


def pfm_sine_terms(phi, f_att, f_rep, k: float) -> HeadingTerms:
    """Eq 15: -k |F| sin(phi - psi_F) = -k |F_a| sin(phi - psi_a) - k |F_r| sin(phi - psi_r) (exact split)."""
    phi = np.asarray(phi, dtype=float)
    mag_a, psi_a = _polar(f_att, phi.ndim)
    mag_r, psi_r = _polar(f_rep, phi.ndim)
    target = -k * mag_a * np.sin(phi - psi_a)
    obstacle = -k * mag_r * np.sin(phi - psi_r)
    return HeadingTerms(target, obstacle, target + obstacle)


def pfm_fig2_terms(phi, d, p: PFMFig2Params, law: str = "linear") -> HeadingTerms:
    """PFM heading field (``law`` "linear": eq 14, "sine": eq 15) in the Fig-2 scenario at distance d."""
    phi = np.asarray(phi, dtype=float)
    fa, fr = khatib_fig2_forces(d, p)
    terms = {"linear": pfm_linear_terms, "sine": pfm_sine_terms}[law]
    return terms(phi, fa, fr, p.k)


def pfm_fig2_field(p: PFMFig2Params, law: str = "linear") -> Callable[[np.ndarray, np.ndarray], np.ndarray]:
    """``field(phi, d) -> total f`` for the fixed-point finder."""
    return lambda phi, d: pfm_fig2_terms(phi, d, p, law).total


# ------------------------------------------------------------------- Fig 1, PFM polar form, eqs 24-25
def eq30_rate(phi, psi_f, k: float = 1.0, wrap: bool = True):
    """Eq 30, h = -k (phi - psi_F); ``wrap=False`` gives the paper's straight line (phi on the real line)."""
    delta = np.asarray(phi, dtype=float) - psi_f
    return -k * (wrap_angle(delta) if wrap else delta)


def eq31_rate(phi, psi_f, k: float = 1.0):
    """Eq 31, h = -k sin(phi - psi_F): attractor psi_F (slope -k), repeller psi_F + pi (slope +k)."""
    return -k * np.sin(np.asarray(phi, dtype=float) - psi_f)


def pfm_polar_rhs(phi, v, F, psi_f, kd: float) -> tuple[np.ndarray, np.ndarray]:
    """Eqs 26-27: (phi', v') = (-(F/v) sin(phi - psi_F), F cos(phi - psi_F) - kd v), v > 0."""
    s = np.asarray(phi, dtype=float) - psi_f
    return -F * np.sin(s) / v, F * np.cos(s) - kd * v


def pfm_polar_jacobian(phi, v, F, psi_f, kd: float) -> np.ndarray:
    """Eq 29: [[-a/v, b/v^2], [-b, -kd]], a = F cos(phi - psi_F), b = F sin(phi - psi_F); (..., 2, 2)."""
    s = np.asarray(phi, dtype=float) - psi_f
    a, b = F * np.cos(s), F * np.sin(s)
    a, b, v = np.broadcast_arrays(a, b, np.asarray(v, dtype=float))
    row0 = np.stack([-a / v, b / v**2], axis=-1)
    row1 = np.stack([-b, np.full_like(a, -kd)], axis=-1)
    return np.stack([row0, row1], axis=-2)


def pfm_polar_eigenvalues(phi, v, F, psi_f, kd: float) -> np.ndarray:
    """Closed form below eq 29: -(a + kd v +- sqrt((a - kd v)^2 - 4 b^2)) / (2v); (..., 2) complex.

    At the fixed point (psi_F, F/kd) both equal -kd (double eigenvalue).
    """
    s = np.asarray(phi, dtype=float) - psi_f
    a, b = F * np.cos(s), F * np.sin(s)
    root = np.sqrt(((a - kd * v) ** 2 - 4.0 * b**2) + 0j)
    return np.stack([-(a + kd * v + root) / (2 * v), -(a + kd * v - root) / (2 * v)], axis=-1)


def velocity_rate(v, v_tar, v_obs, c1: float, c2: float):
    """Eq 24: v' = -c1 (v - V_tar) - c2 (v - V_obs)."""
    return -c1 * (v - v_tar) - c2 * (v - v_obs)


def check_relaxation_hierarchy(lambda_t: float, beta1: float, c1: float, c2: float,
                               factor: float = 10.0) -> list[str]:
    """Eq 25: lambda_t << c1, beta1 << c2, lambda_t << beta1; 'a << b' read as b >= factor * a.

    Returns human-readable warnings, empty when the hierarchy holds.
    """
    checks = [("lambda_t", lambda_t, "c1", c1, "the velocity must relax faster than the target term"),
              ("beta1", beta1, "c2", c2, "the velocity must relax faster than the obstacle repulsion"),
              ("lambda_t", lambda_t, "beta1", beta1, "obstacle avoidance must take precedence")]
    return [f"eq 25 violated: {a} << {b} required ({b} = {vb:.3g} < {factor:g} x {a} = {factor * va:.3g}); {why}"
            for a, va, b, vb, why in checks if not vb >= factor * va]

"""The harmonic dipole potential of harmonic_smc and its collision-cone, time-varying version.

All functions are batched over any leading dimensions (points ``(..., 2)``, scalars ``(...)``).

Static dipole (section III-A): U = -rho0 ln(1/delta0) + rho1 ln(1/delta1) with rho0 = 1, rho1 = R/(R + D),
delta0 = |p - goal|, delta1 = |p - obstacle centre|, D = |obstacle centre - goal|. So
E = -grad U = -(p - goal)/delta0^2 + rho1 (p - o)/delta1^2 (eq 6).

Time-varying dipole (eq 18): U = R~/(R~ + D) ln(R~/delta1) - ln(1/delta0), with the security radius R~ raised
by the collision cone (eqs 14-17, 19-20):
    V_r = (V_O - V_R) . e,  V_theta = (V_O - V_R) x e    (eq 14; e the unit vector robot -> obstacle)
    beta = |V_theta| / sqrt(V_theta^2 + V_r^2)           (eq 19)
    R~ = min(Rbar, R + h / (r beta)) if V_r < 0, else R   (eqs 19-20; r = delta1).
Where R~ = R + h/(r beta) (not saturated) it depends on r, and -grad U gains the radial term of the proof of
Theorem 1 (eq 26, printed garbled; this is the derivative of eq 18 through R~(r), beta held fixed):
    E2(r) = h (D ln(R~/r) + R~ + D) / (r^2 beta (R~ + D)^2)    along (p - o)/r.
``law.radius_gradient=False`` drops E2 (the plain dipole with the current R~). :class:`DipoleLaw` holds the
parameters, beta's 0/0 guard (``speed_floor``) and the ablations.

The radius law has three branches: R~ = R (V_r >= 0), R~ = R + h/(r beta) ("grown") and R~ = Rbar
(saturated); E jumps between them. ``branch=(approaching, grown)`` evaluates E on given branches (e.g. those
at time t, to differentiate phi_d along the motion without differencing across a switch).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pfnav.arrays import is_jax, namespace


def _dot(a, b):
    return a[..., 0] * b[..., 0] + a[..., 1] * b[..., 1]


def collision_cone(position, robot_velocity, centre, obstacle_velocity):
    """``(r, V_r, V_theta)`` of eq 14: distance robot-obstacle centre, radial and tangential relative speed.

    V_r < 0: the two approach each other. Eq 16 (with constant velocities a collision is coming iff
    V_theta^2 <= R^2 V_r^2 / (r^2 - R^2)) is :func:`in_collision_cone`."""
    xp = namespace(position, robot_velocity, centre, obstacle_velocity)
    rel = xp.asarray(centre) - position
    r = xp.sqrt(_dot(rel, rel))
    e = rel / xp.maximum(r, 1e-300)[..., None]
    w = xp.asarray(obstacle_velocity) - robot_velocity
    return r, _dot(w, e), e[..., 0] * w[..., 1] - e[..., 1] * w[..., 0]


def in_collision_cone(r, v_r, v_theta, R):
    """Eq 16 with V_r < 0 (eq 15): the relative velocity points into the collision cone of radius R."""
    return (v_r < 0) & (v_theta**2 * (r**2 - R**2) <= R**2 * v_r**2)


@dataclass(frozen=True)
class DipoleLaw:
    """The parameters of eqs 18-20 and the ablations of the harmonic_smc term that change them (each off by
    default; :class:`pfnav.control.harmonic_smc.HarmonicSMCSpec` declares them).

    ``speed_floor``: beta's 0/0 guard. Where the relative speed |V_O - V_R| is below it, the direction of
    the relative velocity (and so beta of eq 19) is undefined and the distance changes by less than
    ``speed_floor`` m/s: no trend to collide, R~ = R (eq 20's branch)."""

    R: float = 1.0
    R_max: float = 20.0
    h: float = 2.0
    collision_cone: bool = True
    radius_gradient: bool = True  # E2 of eq 26
    speed_floor: float = 0.0
    rho1_fixed: bool = False  # rho1 = R/(R + D) at the base R, not R~/(R~ + D)
    cone_reversed: bool = False  # the radius grows when V_r > 0 (eqs 19-20 swapped)
    e2_sign: bool = False  # E2 with the opposite sign
    no_beta: bool = False  # R~ = R + h/r (beta of eq 19 dropped)
    obstacle_sign: bool = False  # the obstacle's part of eq 18 with the opposite sign (it attracts)


def security_radius(r, v_r, v_theta, law: DipoleLaw, branch=None):
    """``(R~, beta, approaching, grown)``: eqs 19-20; ``approaching`` is V_r < 0 (and the relative speed at
    least ``law.speed_floor``), ``grown`` marks where R~ = R + h/(r beta) < Rbar (E2 applies). With
    ``branch = (approaching, grown)`` given, those branches are used instead of the ones (r, V_r, V_theta)
    select (the radius formula of each branch continued); ``branch="first"``: the branches selected at
    index 0 of the leading axis, used along all of it.

    beta = 0 (heading straight at each other) makes h/(r beta) infinite, so R~ = Rbar."""
    xp = namespace(r, v_r, v_theta)
    speed = xp.hypot(v_theta, v_r)
    moving = speed > 0
    beta = xp.where(moving, xp.abs(v_theta) / xp.where(moving, speed, 1.0), 1.0)
    if law.no_beta:
        beta = xp.ones_like(beta)
    with np.errstate(divide="ignore"):
        raised = law.R + law.h / (r * beta)
    if branch is None or isinstance(branch, str):
        closing = (v_r > 0) if law.cone_reversed else (v_r < 0)
        approaching = closing & (speed >= law.speed_floor)
        grown = approaching & (raised < law.R_max)
        if branch == "first":
            approaching, grown = (xp.broadcast_to(b[:1], r.shape) for b in (approaching, grown))
    else:
        approaching, grown = (xp.broadcast_to(b, r.shape) for b in branch)
    radius = xp.where(grown, raised, xp.where(approaching, law.R_max, law.R))
    return radius, beta, approaching, grown


def dipole_field(position, goal, centre, radius, D, obstacle_sign: float = 1.0):
    """E = -grad U of the dipole with rho0 = 1, rho1 = radius/(radius + D) (eqs 6, 18 at fixed R~)."""
    to_goal = position - goal
    to_obstacle = position - centre
    rho1 = obstacle_sign * radius / (radius + D)
    return (-to_goal / _dot(to_goal, to_goal)[..., None]
            + (rho1 / _dot(to_obstacle, to_obstacle))[..., None] * to_obstacle)


def radius_gradient_term(r, radius, D, beta, h):
    """E2(r) of eq 26: the radial part of -grad U from R~ = R + h/(r beta) depending on r (> 0 for r < R~)."""
    xp = namespace(r, radius, D, beta)
    return h * (D * xp.log(radius / r) + radius + D) / (r**2 * beta * (radius + D) ** 2)


def time_varying_field(position, robot_velocity, goal, centre, obstacle_velocity, law: DipoleLaw, branch=None):
    """E (eq 18 with eqs 19-20) of one obstacle and its diagnostics.

    Returns ``E (..., 2)`` and a dict of ``(...)`` arrays: r (= delta1), V_r, V_theta, beta, radius (R~),
    d = r - R~ (the distance used by the multi-obstacle algorithm), and the radius branch (approaching,
    grown; see :func:`security_radius`, which ``branch`` is passed to)."""
    r, v_r, v_theta = collision_cone(position, robot_velocity, centre, obstacle_velocity)
    xp = namespace(r, goal)
    if law.collision_cone:
        radius, beta, approaching, grown = security_radius(r, v_r, v_theta, law, branch)
    else:
        radius, beta = xp.full_like(r, law.R), xp.ones_like(r)
        approaching = grown = np.zeros(r.shape, dtype=bool)
    diff = xp.asarray(centre) - goal
    D = xp.sqrt(_dot(diff, diff)) * xp.ones_like(r)
    strength = xp.full_like(r, law.R) if law.rho1_fixed else radius
    E = dipole_field(position, goal, centre, strength, D, -1.0 if law.obstacle_sign else 1.0)
    # eagerly E2 is skipped where no radius has grown (the same E); traced, it is always added (masked)
    if law.radius_gradient and (is_jax(grown) or np.any(grown)):
        with np.errstate(all="ignore"):
            e2 = xp.where(grown, radius_gradient_term(r, radius, D, beta, law.h), 0.0)
        if law.e2_sign:
            e2 = -e2
        E = E + (e2 / xp.maximum(r, 1e-300))[..., None] * (position - centre)
    return E, {"r": r, "V_r": v_r, "V_theta": v_theta, "beta": beta, "radius": radius, "d": r - radius,
               "approaching": approaching, "grown": grown}

"""Reference generation of harmonic_smc (eqs 7-8): heading along the anti-gradient, speed profile.

phi_d = Atan(E_y / E_x), four-quadrant, in [-pi, pi) (eq 7).
vd = min(a0 t, v0, sqrt(2 a0 zeta)), zeta = |p - p_G| (eq 8): a start ramp, cruise, and a goal approach
that reaches the goal in finite time. vd < v0 exactly inside the safe zone zeta < v0^2 / (2 a0) (eq 27),
once the ramp is over (t > v0 / a0).
"""

from __future__ import annotations

import numpy as np

from pfnav.arrays import namespace


def wrap_angle(angle):
    """Angle in [-pi, pi)."""
    return (namespace(angle).asarray(angle) + np.pi) % (2 * np.pi) - np.pi


def desired_heading(E: np.ndarray) -> np.ndarray:
    """phi_d of eq 7 from E ``(..., 2)``."""
    return wrap_angle(namespace(E).arctan2(E[..., 1], E[..., 0]))


def speed_profiles(t, zeta, a0: float, v0: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three profiles of eq 8 (Fig 5): ``(a0 t, v0, sqrt(2 a0 zeta))`` broadcast to zeta's shape."""
    xp = namespace(t, zeta)
    zeta = xp.asarray(zeta, dtype=float)
    return (xp.broadcast_to(a0 * xp.asarray(t, dtype=float), zeta.shape), xp.full(zeta.shape, float(v0)),
            xp.sqrt(2 * a0 * xp.maximum(zeta, 0.0)))


def desired_speed(t, zeta, a0: float, v0: float) -> np.ndarray:
    """vd of eq 8."""
    return np.minimum.reduce(speed_profiles(t, zeta, a0, v0))


def safe_zone_radius(a0: float, v0: float) -> float:
    """Eq 27: v0^2 / (2 a0)."""
    return v0**2 / (2 * a0)

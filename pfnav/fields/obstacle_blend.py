"""The multiple-obstacle algorithm of harmonic_smc section VI: blend the per-obstacle anti-gradients.

With d_j = delta1(j) - R~(j) (distance to obstacle j's security circle) and a tolerance Delta_d-bar:
Delta d_k = d_k - d_min; mu_k = 0 if Delta d_k > Delta_d-bar, else 1 - Delta d_k / Delta_d-bar;
E_chosen = sum_k mu_k E_k / sum_k mu_k. Delta_d-bar = 0 keeps only the nearest obstacle (eq 28).
The paper sorts the obstacles first; the weights do not depend on the order, so no sort is needed.
``nearest`` (an index per point) measures Delta d_k from that obstacle instead of the current nearest one:
the weights of a given ordering continued (used to differentiate the blended field without differencing
across a change of the nearest obstacle).
"""

from __future__ import annotations

import numpy as np

from pfnav.arrays import namespace


def nearest_obstacle(d: np.ndarray) -> np.ndarray:
    """Index ``(...)`` of the obstacle with the smallest d (the first of equals)."""
    return namespace(d).argmin(d, axis=-1)


def blend_weights(d: np.ndarray, tolerance: float, nearest: np.ndarray | None = None) -> np.ndarray:
    """mu ``(..., n)`` from the security-circle distances d ``(..., n)``; the nearest has mu = 1."""
    xp = namespace(d, nearest)
    if nearest is None:
        reference = xp.min(d, axis=-1, keepdims=True)
    else:
        chosen = xp.arange(d.shape[-1]) == xp.asarray(nearest)[..., None]  # one-hot (..., n)
        reference = xp.sum(xp.where(chosen, d, 0.0), axis=-1, keepdims=True)
    delta = d - reference
    if tolerance <= 0:
        if nearest is None:
            return (delta <= 0).astype(float)
        return xp.broadcast_to(chosen, d.shape).astype(float)
    return xp.where(delta > tolerance, 0.0, 1.0 - delta / tolerance)


def blend(fields: np.ndarray, d: np.ndarray, tolerance: float,
          nearest: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``(E_chosen (..., 2), mu (..., n))`` from per-obstacle fields ``(..., n, 2)``."""
    xp = namespace(fields, d)
    mu = blend_weights(d, tolerance, nearest)
    return xp.sum(mu[..., None] * fields, axis=-2) / xp.sum(mu, axis=-1)[..., None], mu

"""The multiple-obstacle algorithm of harmonic_smc section VI: blend the per-obstacle anti-gradients.

With d_j = delta1(j) - R~(j) (distance to obstacle j's security circle) and a tolerance Delta_d-bar:
Delta d_k = d_k - d_min; mu_k = 0 if Delta d_k > Delta_d-bar, else 1 - Delta d_k / Delta_d-bar;
E_chosen = sum_k mu_k E_k / sum_k mu_k. Delta_d-bar = 0 keeps only the nearest obstacle (eq 28).
The paper sorts the obstacles first; the weights do not depend on the order, so no sort is needed.
"""

from __future__ import annotations

import numpy as np


def blend_weights(d: np.ndarray, tolerance: float) -> np.ndarray:
    """mu ``(..., n)`` from the security-circle distances d ``(..., n)``; the nearest has mu = 1."""
    delta = d - np.min(d, axis=-1, keepdims=True)
    if tolerance <= 0:
        return (delta <= 0).astype(float)
    return np.where(delta > tolerance, 0.0, 1.0 - delta / tolerance)


def blend(fields: np.ndarray, d: np.ndarray, tolerance: float) -> tuple[np.ndarray, np.ndarray]:
    """``(E_chosen (..., 2), mu (..., n))`` from per-obstacle fields ``(..., n, 2)``."""
    mu = blend_weights(d, tolerance)
    return np.sum(mu[..., None] * fields, axis=-2) / np.sum(mu, axis=-1)[..., None], mu

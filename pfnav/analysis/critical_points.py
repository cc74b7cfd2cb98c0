"""Critical points of a 2-D potential U(x, y) and their type for the damped point mass (paper eqs 9-13).

x'' = -grad U(x) - kd x'  as  X' = (v, -grad U - kd v): at a critical point x~ of U the Jacobian is
[[0, I], [-H, -kd I]] (eq 11, H the Hessian of U at x~). Its eigenvalues solve s^2 + kd s + h = 0 for
each Hessian eigenvalue h, i.e. eqs 12-13. Classification of the flow's fixed point (x~, 0):
"sink" (all Re mu < 0: a minimum of U with kd > 0), "saddle" (Re mu of both signs: a maximum or a saddle
of U with kd > 0), "source" (all Re mu > 0, kd < 0 only), "non-hyperbolic" (some |Re mu| <= tol, e.g.
kd = 0 or a degenerate Hessian).

Search: seeds at the discrete local minima of |grad U|^2 on an n x n grid of the box, refined with
:func:`scipy.optimize.root` on grad U (Hessian as its Jacobian), kept when converged inside the box with
|grad U| <= gtol, deduplicated. Derivatives by central differences unless ``grad`` / ``hess`` are given.
``U(x, y)`` is batched: arrays in, array of the same shape out.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

Potential = Callable[[np.ndarray, np.ndarray], np.ndarray]


@dataclass(frozen=True)
class CriticalPoint:
    x: float
    y: float
    kind: str  # flow type: "sink" | "saddle" | "source" | "non-hyperbolic"
    potential_kind: str  # "minimum" | "maximum" | "saddle" | "degenerate" (from the Hessian)
    eigenvalues: np.ndarray  # (4,) complex, eigenvalues of the eq-11 Jacobian
    hessian: np.ndarray  # (2, 2)
    value: float  # U(x, y)


def gradient_fd(U: Potential, x, y, step: float = 1e-6) -> np.ndarray:
    """Central-difference grad U, shape x.shape + (2,)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    gx = (U(x + step, y) - U(x - step, y)) / (2 * step)
    gy = (U(x, y + step) - U(x, y - step)) / (2 * step)
    return np.stack([gx, gy], axis=-1)


def hessian_fd(U: Potential, x: float, y: float, step: float = 1e-4) -> np.ndarray:
    """Central second differences of U at one point, (2, 2) symmetric."""
    h = step
    xs = x + h * np.array([1, -1, 0, 0, 1, 1, -1, -1, 0], dtype=float)
    ys = y + h * np.array([0, 0, 1, -1, 1, -1, 1, -1, 0], dtype=float)
    u = np.asarray(U(xs, ys), dtype=float)
    a = (u[0] - 2 * u[8] + u[1]) / h**2
    c = (u[2] - 2 * u[8] + u[3]) / h**2
    b = (u[4] - u[5] - u[6] + u[7]) / (4 * h**2)
    return np.array([[a, b], [b, c]])


def flow_jacobian(hessian: np.ndarray, kd: float) -> np.ndarray:
    """Eq 11: [[0, I], [-H, -kd I]] for a (n, n) Hessian -> (2n, 2n)."""
    hessian = np.asarray(hessian, dtype=float)
    n = hessian.shape[0]
    eye = np.eye(n)
    return np.block([[np.zeros((n, n)), eye], [-hessian, -kd * eye]])


def damped_eigenvalues(hessian: np.ndarray, kd: float) -> np.ndarray:
    """Eigenvalues of the eq-11 Jacobian by ``numpy.linalg.eigvals`` (complex, sorted by real part)."""
    mu = np.linalg.eigvals(flow_jacobian(hessian, kd)).astype(complex)
    return mu[np.lexsort((mu.imag, mu.real))]


def damped_eigenvalues_closed_form(A: float, B: float, C: float, kd: float) -> np.ndarray:
    """Eqs 12-13: mu = (-kd +- sqrt(kd^2 - delta1 +- delta2)) / 2.

    delta1 = 2 (A + C), delta2 = 2 sqrt((A - C)^2 + 4 B^2), A, B, C the Hessian entries.
    Order: mu_1, mu_2 (with +delta2), mu_3, mu_4 (with -delta2); complex.
    """
    d1, d2 = 2 * (A + C), 2 * np.sqrt((A - C) ** 2 + 4 * B**2)
    r12, r34 = np.sqrt(kd**2 - d1 + d2 + 0j), np.sqrt(kd**2 - d1 - d2 + 0j)
    return np.array([(-kd + r12) / 2, (-kd - r12) / 2, (-kd + r34) / 2, (-kd - r34) / 2])


def classify_flow(eigenvalues: np.ndarray, tol: float = 1e-9) -> str:
    re = np.real(eigenvalues)
    scale = tol * max(1.0, float(np.max(np.abs(eigenvalues))))
    if np.any(np.abs(re) <= scale):
        return "non-hyperbolic"
    if np.all(re < 0):
        return "sink"
    if np.all(re > 0):
        return "source"
    return "saddle"


def classify_hessian(hessian: np.ndarray, tol: float = 1e-9) -> str:
    h = np.linalg.eigvalsh(np.asarray(hessian, dtype=float))
    scale = tol * max(1.0, float(np.max(np.abs(h))))
    if np.any(np.abs(h) <= scale):
        return "degenerate"
    return "minimum" if np.all(h > 0) else "maximum" if np.all(h < 0) else "saddle"


def analyse_point(U: Potential, x: float, y: float, kd: float, hess: Callable | None = None,
                  hess_step: float = 1e-4, tol: float = 1e-6) -> CriticalPoint:
    """Hessian, eq-11 eigenvalues and classification at a given critical point."""
    H = np.asarray(hess(x, y), dtype=float) if hess is not None else hessian_fd(U, x, y, hess_step)
    H = 0.5 * (H + H.T)
    mu = damped_eigenvalues(H, kd)
    value = float(np.asarray(U(np.array([x]), np.array([y])))[0])
    return CriticalPoint(float(x), float(y), classify_flow(mu, tol), classify_hessian(H, tol), mu, H, value)


def find_critical_points(U: Potential, box: tuple[tuple[float, float], tuple[float, float]], kd: float,
                         n_grid: int = 41, grad: Callable | None = None, hess: Callable | None = None,
                         gtol: float = 1e-7, dedupe_tol: float = 1e-6, fd_step: float | None = None,
                         tol: float = 1e-6) -> list[CriticalPoint]:
    """Critical points of U in ``box = ((xmin, xmax), (ymin, ymax))`` (m), classified for damping kd.

    ``grad(x, y) -> (..., 2)`` and ``hess(x, y) -> (2, 2)`` are optional analytic derivatives. ``gtol``:
    acceptance threshold on |grad U| relative to max(1, typical |grad U| on the grid). Sorted by (x, y).
    """
    from scipy.optimize import root

    (x0, x1), (y0, y1) = box
    size = max(x1 - x0, y1 - y0)
    step = fd_step if fd_step is not None else 1e-6 * size
    gfun = grad if grad is not None else (lambda x, y: gradient_fd(U, x, y, step))
    xs, ys = np.linspace(x0, x1, n_grid), np.linspace(y0, y1, n_grid)
    X, Y = np.meshgrid(xs, ys, indexing="ij")
    with np.errstate(all="ignore"):
        G = np.asarray(gfun(X, Y), dtype=float)
    g2 = np.where(np.isfinite(G).all(axis=-1), np.sum(G**2, axis=-1), np.inf)
    gscale = max(1.0, float(np.median(np.sqrt(g2[np.isfinite(g2)])))) if np.isfinite(g2).any() else 1.0
    pad = np.pad(g2, 1, constant_values=np.inf)
    neigh = np.stack([pad[1 + i:n_grid + 1 + i, 1 + j:n_grid + 1 + j]
                      for i in (-1, 0, 1) for j in (-1, 0, 1) if (i, j) != (0, 0)])
    seeds = np.argwhere(np.isfinite(g2) & (g2 <= neigh.min(axis=0)))

    def fun(p):
        return np.asarray(gfun(np.array([p[0]]), np.array([p[1]])), dtype=float).reshape(2)

    def jac(p):
        if hess is not None:
            return np.asarray(hess(p[0], p[1]), dtype=float)
        return hessian_fd(U, p[0], p[1], 1e2 * step)

    found: list[np.ndarray] = []
    for i, j in seeds:
        with np.errstate(all="ignore"):
            sol = root(fun, np.array([X[i, j], Y[i, j]]), jac=jac, method="hybr")
        p = sol.x
        inside = x0 <= p[0] <= x1 and y0 <= p[1] <= y1
        if not (inside and np.all(np.isfinite(p))) or not np.linalg.norm(fun(p)) <= gtol * gscale:
            continue
        if all(np.linalg.norm(p - q) > dedupe_tol * max(1.0, size) for q in found):
            found.append(p)
    found.sort(key=lambda q: (q[0], q[1]))
    return [analyse_point(U, q[0], q[1], kd, hess, 1e2 * step, tol) for q in found]

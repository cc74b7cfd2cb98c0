"""Fixed points of a 1-D heading field f(phi) on the circle, over a parameter grid (Figs 3, 4, 5, 7).

Method (no hand-written Newton):

1. sample f on the offset periodic grid phi_j = -pi + (j + 1/2) h, h = 2 pi / n_grid (so the symmetric
   points 0 and pi are cell midpoints); an exact zero sample takes the sign of the preceding sample;
2. every cell with a sign change is refined with :func:`scipy.optimize.brentq` (``xtol`` ~ 1e-13);
3. zero or jump: at the refined point x, m(delta) = max |f(x +- delta)| is compared for delta = 1e-7 and
   1e-9 (scaled down in sub-cells): a true zero scales m by ~1e-2, a discontinuity keeps it (ratio > 0.3);
4. kind from the sign change: + to - (increasing phi) is an attractor, - to + a repeller. Slope: central
   difference f'(x) with step min(1e-6, cell/8). **Jumps** get slope ``-inf`` (attractor) / ``+inf``
   (repeller), so ``np.isfinite(slope)`` separates zero crossings from discontinuities;
5. near-degenerate structure: if the slope sign contradicts the sign change (three zeros in one cell,
   e.g. just past a pitchfork) or the zero is flat (|f'| < 1e-3 x the 99th percentile of the grid's
   |secant slopes|), the cell is resampled with ``n_sub`` = 64 sub-cells and scanned again
   (contradictions: up to ``max_depth`` levels); a pair of zeros inside one cell with no sign change at
   the samples (e.g. just past a saddle-node, or a pair closer than h) is caught at each discrete local
   minimum of |f| by :func:`scipy.optimize.minimize_scalar` on the two neighbouring cells: if s f
   reaches the other sign, both halves are bracketed and refined. Touching zeros (even multiplicity)
   are not fixed points of either kind and are not reported; at an exactly degenerate point (e.g. the
   pitchfork distance itself) one point is reported with slope ~ 0, located to ~ noise^(1/3).

Rows are ``(d, phi, kind, slope)``: d the grid parameter (usually the obstacle distance, m), phi in
radians wrapped to (-pi, pi], kind "attractor" or "repeller", slope = f'(phi*) (1/s; strength = |slope|).
"""

from __future__ import annotations

import csv
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

TWO_PI = 2.0 * np.pi
FIXED_POINT_DTYPE = np.dtype([("d", "f8"), ("phi", "f8"), ("kind", "U9"), ("slope", "f8")])
CSV_COLUMNS = ("d", "phi", "kind", "slope")


def _wrap(x):
    return np.pi - np.mod(np.pi - np.asarray(x, dtype=float), TWO_PI)


@dataclass(frozen=True)
class FixedPoint:
    phi: float  # rad, in (-pi, pi]
    kind: str  # "attractor" | "repeller"
    slope: float  # f'(phi*); -inf / +inf at a jump
    d: float = float("nan")  # the grid parameter this point belongs to

    @property
    def strength(self) -> float:
        return abs(self.slope)

    @property
    def is_jump(self) -> bool:
        return not np.isfinite(self.slope)


class _Finder:
    def __init__(self, g: Callable[[np.ndarray], np.ndarray], xtol: float, max_depth: int, n_sub: int):
        self.gv = lambda x: np.asarray(g(_wrap(x)), dtype=float)  # f evaluated on wrapped angles only
        self.xtol, self.max_depth, self.n_sub = xtol, max_depth, n_sub
        self.scale = self.slope_scale = 0.0
        self.flat = 1e-3  # |f'| below flat * slope_scale counts as near-degenerate

    def g1(self, x: float) -> float:
        return float(self.gv(np.array([x]))[0])

    def scan(self, x0: float, h: float, y: np.ndarray, periodic: bool, depth: int) -> list[tuple]:
        """Samples y_j = f(x0 + j h); cells j -> j+1 (and the closing cell when periodic)."""
        n = len(y)
        sign = np.sign(y)
        nz = np.flatnonzero(sign)
        if nz.size == 0:
            return []
        # exact zeros take the sign of the preceding sample (cyclically when periodic)
        idx = np.where(sign != 0, np.arange(n), -1)
        idx = np.maximum.accumulate(idx)
        first = nz[-1] if periodic else nz[0]
        sign = sign[np.where(idx >= 0, idx, first)]
        m = n if periodic else n - 1
        nxt = np.arange(1, m + 1) % n
        out: list[tuple] = []
        for j in np.flatnonzero(sign[:m] != sign[nxt]):
            a = x0 + j * h
            out += self.cell(a, a + h, y[j], y[nxt[j]], sign[j] > 0, depth)
        # pairs of zeros hidden inside cells: discrete local minima of |f| without a sign change
        ay = np.abs(y)
        lo, hi = (np.arange(n) - 1) % n, (np.arange(n) + 1) % n
        cand = (sign[lo] == sign) & (sign[hi] == sign) & (ay < ay[lo]) & (ay <= ay[hi]) & (y != 0)
        if not periodic:
            cand[[0, n - 1]] = False
        for j in np.flatnonzero(cand):
            out += self.rescue(x0 + j * h, h, y[lo[j]], y[hi[j]], sign[j], depth)
        return out

    def rescue(self, xc: float, h: float, ya: float, yb: float, s: float, depth: int) -> list[tuple]:
        from scipy.optimize import minimize_scalar

        a, b = xc - h, xc + h
        res = minimize_scalar(lambda x: s * self.g1(x), bounds=(a, b), method="bounded",
                              options={"xatol": min(1e-12, h * 1e-6)})
        ym = s * float(res.fun)
        if not ym * s < 0.0:
            return []
        return self.cell(a, res.x, ya, ym, s > 0, depth) + self.cell(res.x, b, ym, yb, s < 0, depth)

    def cell(self, a: float, b: float, ya: float, yb: float, plus_to_minus: bool, depth: int) -> list[tuple]:
        from scipy.optimize import brentq

        kind = "attractor" if plus_to_minus else "repeller"
        fa, fb = self.g1(a), self.g1(b)  # re-evaluated: batched and scalar calls may differ by an ulp
        if fa == 0.0 or fb == 0.0 or (fa > 0) == (fb > 0):
            x = a if abs(fa) <= abs(fb) else b  # crossing at the level of the evaluation noise
        else:
            x = brentq(self.g1, a, b, xtol=self.xtol, rtol=4 * np.finfo(float).eps, maxiter=500)
        w = b - a
        d1 = min(1e-7, w / 8)
        m1 = max(abs(self.g1(x - d1)), abs(self.g1(x + d1)))
        m2 = max(abs(self.g1(x - d1 / 100)), abs(self.g1(x + d1 / 100)))
        if m1 > 1e-12 * self.scale and m2 > 0.3 * m1:
            return [(x, kind, -np.inf if plus_to_minus else np.inf)]
        step = min(1e-6, w / 8)
        slope = (self.g1(x + step) - self.g1(x - step)) / (2 * step)
        inconsistent = not ((slope < 0) == plus_to_minus and slope != 0)
        flat = depth == 0 and abs(slope) < self.flat * self.slope_scale
        if depth < self.max_depth and (inconsistent or flat):
            # more zeros may hide in this cell (near-degenerate, e.g. next to a pitchfork): look closer
            hs = w / self.n_sub
            ys = self.gv(a + hs * np.arange(self.n_sub + 1))
            ys[0], ys[-1] = ya, yb
            sub = self.scan(a, hs, ys, periodic=False, depth=depth + 1)
            if sub:
                return sub
        return [(x, kind, slope)]

    def run(self, x0: float, h: float, y: np.ndarray) -> list[tuple]:
        y = np.asarray(y, dtype=float)
        self.scale = float(np.max(np.abs(y))) if y.size else 0.0
        # 99th percentile of |secant slope|: a jump (one cell) does not make every zero look flat
        self.slope_scale = float(np.percentile(np.abs(np.diff(y, append=y[:1])), 99)) / h if y.size else 0.0
        found = [(float(_wrap(x)), k, float(s)) for x, k, s in self.scan(x0, h, y, True, 0)]
        pts = sorted((np.pi if x < -np.pi + 1e-12 else x, k, s) for x, k, s in found)  # -pi + 0 is pi
        keep: list[tuple] = []  # dedupe (a zero can be reached from two brackets)
        for p in pts:
            if not keep or abs(_wrap(p[0] - keep[-1][0])) > 1e-10:
                keep.append(p)
        if len(keep) > 1 and abs(_wrap(keep[0][0] - keep[-1][0])) <= 1e-10:
            keep.pop()
        return keep


def phi_grid(n_grid: int) -> np.ndarray:
    """The offset periodic sampling grid used by the finder: -pi + (j + 1/2) 2pi/n_grid."""
    return -np.pi + (np.arange(n_grid) + 0.5) * (TWO_PI / n_grid)


def find_fixed_points(f: Callable[[np.ndarray], np.ndarray], n_grid: int = 4096, *, xtol: float = 1e-13,
                      max_depth: int = 4, n_sub: int = 64, d: float = float("nan"),
                      samples: np.ndarray | None = None) -> list[FixedPoint]:
    """Fixed points of phi' = f(phi) on the circle; ``f`` maps a 1-D array of angles in (-pi, pi] to f.

    ``samples``: f on :func:`phi_grid` if already computed (batched callers). Sorted by phi.
    """
    x = phi_grid(n_grid)
    y = f(x) if samples is None else samples
    finder = _Finder(f, xtol, max_depth, n_sub)
    return [FixedPoint(phi, kind, slope, d) for phi, kind, slope in finder.run(x[0], x[1] - x[0], y)]


def fixed_points_on_grid(field: Callable[[np.ndarray, np.ndarray], np.ndarray], params: Iterable[float],
                         n_grid: int = 4096, **kwargs) -> np.ndarray:
    """Fixed points of phi' = field(phi, d) for every d in ``params``; structured array (FIXED_POINT_DTYPE).

    ``field`` is batched: it is called with phi of shape (B, n_grid) and d of shape (B, 1) (numpy
    broadcasting; B <= 2^17 / n_grid per call), then with (1, m) and (1, 1) during refinement. kwargs go to
    :func:`find_fixed_points`. Rows ordered by d, then phi.
    """
    d = np.asarray(list(params) if not isinstance(params, np.ndarray) else params, dtype=float).ravel()
    x = phi_grid(n_grid)
    # bound one batched evaluation: fields broadcast over sensors and images (x 50 for 10 sensors)
    chunk = max(1, 2**17 // n_grid)
    parts = [np.asarray(field(np.tile(x, (dc.size, 1)), dc[:, None]), dtype=float).reshape(dc.size, n_grid)
             for dc in np.array_split(d, -(-d.size // chunk))] if d.size else []
    y = np.concatenate(parts) if parts else np.zeros((0, n_grid))
    rows = []
    for b, db in enumerate(d):
        def fb(phi, _d=db):
            return np.asarray(field(np.asarray(phi, dtype=float)[None, :], np.array([[_d]])))[0]
        pts = find_fixed_points(fb, n_grid, d=db, samples=y[b], **kwargs)
        rows += [(p.d, p.phi, p.kind, p.slope) for p in pts]
    return np.array(rows, dtype=FIXED_POINT_DTYPE)


def as_array(points: Iterable[FixedPoint]) -> np.ndarray:
    """FixedPoint rows -> structured array with fields d, phi, kind, slope."""
    return np.array([(p.d, p.phi, p.kind, p.slope) for p in points], dtype=FIXED_POINT_DTYPE)


def write_csv(rows: np.ndarray | Iterable[FixedPoint], path: str | Path) -> Path:
    """CSV with header ``d,phi,kind,slope`` (jumps written as inf / -inf, 17 significant digits)."""
    rows = rows if isinstance(rows, np.ndarray) else as_array(rows)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(CSV_COLUMNS)
        for r in rows:
            w.writerow([repr(float(r["d"])), repr(float(r["phi"])), str(r["kind"]), repr(float(r["slope"]))])
    return path


def read_csv(path: str | Path) -> np.ndarray:
    with Path(path).open(newline="") as fh:
        rows = [(float(r["d"]), float(r["phi"]), r["kind"], float(r["slope"])) for r in csv.DictReader(fh)]
    return np.array(rows, dtype=FIXED_POINT_DTYPE)


def counts(rows: np.ndarray, params: Iterable[float] | None = None) -> dict[float, tuple[int, int]]:
    """{d: (n_attractors, n_repellers)}; ``params`` lists every d (also those without fixed points)."""
    ds = np.unique(rows["d"]) if params is None else np.asarray(list(params), dtype=float)
    return {float(dv): (int(np.sum((rows["d"] == dv) & (rows["kind"] == "attractor"))),
                        int(np.sum((rows["d"] == dv) & (rows["kind"] == "repeller")))) for dv in ds}


def transitions(rows: np.ndarray, params: Iterable[float] | None = None) -> list[tuple]:
    """Where the (attractors, repellers) counts change along d: [(d_before, d_after, counts_b, counts_a)]."""
    c = sorted(counts(rows, params).items())
    return [(d0, d1, c0, c1) for (d0, c0), (d1, c1) in zip(c[:-1], c[1:], strict=True) if c0 != c1]

"""Harmonic potentials in the band A_delta around an obstacle (paper ``vector_potential``, section "The
Steering Control", eqs 6-9), by finite differences on a uniform grid with ``scipy.sparse``.

Conventions used throughout ``pfnav.fields``:

* Grid arrays have shape ``(nx, ny)``; ``a[i, j]`` is the value at ``(x0 + i h, y0 + j h)``.
* ``sdf(points (N, 2)) -> (N,)`` is the obstacle's signed distance (negative inside, Lipschitz 1). The band
  is A_delta = {0 < sdf < band_width}; Gamma = {sdf = 0} (the obstacle boundary) and Gamma_delta =
  {sdf = band_width} (the band's outer boundary).
* Eq 6 gives V1n = C on Gamma and 0 on Gamma_delta, so grad V1n points INTO the obstacle and the paper's
  Q_n = grad V1n / |grad V1n| points inward (its flow lines of eq 8 are traced along -Q_n, i.e. outward).
  :func:`normal_field` returns a field with ``direction = -1``: its unit vectors are -grad V1n/|grad V1n|,
  the OUTWARD normal, which is the direction the PPC must push.
* Dirichlet data on curved boundaries: Shortley-Weller unequal arms, the crossing of each grid line with
  Gamma / Gamma_delta found by bisection of the sdf on the grid segment. This is second order in the max
  norm (the plain staircase treatment is first order). The Neumann problem of eq 8 (cut-cell finite
  volumes) and the flow lines are in ``pfnav.fields.flowlines``.

Magnitude fields (eqs 7 and 9, both garbled in print; the reading taken here): without the clamp, V2n is
the harmonic function equal to 1 on Gamma and 0 on Gamma_delta, which is exactly V1n / C (no extra solve).
V2t = 1 on Gamma and on Gamma' = {V1n = C/2}, 0 on Gamma_delta is identically 1 between Gamma and Gamma'
and 2 V1n / C beyond, i.e. exactly ``min(1, 2 V1n / C)`` (:func:`lac_strength`). The clamped V2n (value -1
on the trapping part of Gamma') needs a solve: see ``pfnav.fields.flowlines.strength_field``.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from pfnav.arrays import namespace

if TYPE_CHECKING:  # scipy is imported where it is used: `pfnav run` starts without it
    from scipy.interpolate import RegularGridInterpolator

SDF = Callable[[np.ndarray], np.ndarray]
DIRS = ((1, 0), (-1, 0), (0, 1), (0, -1))  # E, W, N, S; the opposite of direction d is d ^ 1
_BISECTIONS = 45  # crossing located to 2**-45 of a cell
_SNAP = 1e-9  # nodes within _SNAP*h of Gamma / Gamma_delta are put on it (avoids arms ~ 1e-16)


@dataclass(frozen=True)
class Grid:
    """Uniform grid: nodes ``(x0 + i h, y0 + j h)``, ``0 <= i < nx``, ``0 <= j < ny``."""

    x0: float
    y0: float
    h: float
    nx: int
    ny: int

    @classmethod
    def around(cls, bbox: tuple[float, float, float, float], pad: float, h: float) -> Grid:
        """Grid aligned to multiples of ``h`` covering ``bbox = (xmin, xmax, ymin, ymax)`` plus ``pad``."""
        xmin, xmax, ymin, ymax = bbox
        i0, j0 = np.floor((xmin - pad) / h + 1e-9), np.floor((ymin - pad) / h + 1e-9)
        nx = int(np.ceil((xmax + pad) / h - 1e-9) - i0) + 1
        ny = int(np.ceil((ymax + pad) / h - 1e-9) - j0) + 1
        return cls(float(i0 * h), float(j0 * h), float(h), nx, ny)

    @property
    def x(self) -> np.ndarray:
        return self.x0 + self.h * np.arange(self.nx)

    @property
    def y(self) -> np.ndarray:
        return self.y0 + self.h * np.arange(self.ny)

    def points(self, offset: float = 0.0, extra: int = 0) -> np.ndarray:
        """Nodes (shifted by ``offset`` cells, ``extra`` more per axis) as ``((nx+extra)*(ny+extra), 2)``."""
        x = self.x0 + self.h * (np.arange(self.nx + extra) + offset)
        y = self.y0 + self.h * (np.arange(self.ny + extra) + offset)
        return np.stack(np.meshgrid(x, y, indexing="ij"), axis=-1).reshape(-1, 2)


def neighbour(a: np.ndarray, di: int, dj: int, fill) -> np.ndarray:
    """``out[i, j] = a[i + di, j + dj]`` (``fill`` past the grid edge); trailing axes are carried."""
    out = np.full_like(a, fill)
    nx, ny = a.shape[:2]
    src = (slice(max(di, 0), nx + min(di, 0)), slice(max(dj, 0), ny + min(dj, 0)))
    dst = (slice(max(-di, 0), nx + min(-di, 0)), slice(max(-dj, 0), ny + min(-dj, 0)))
    out[dst] = a[src]
    return out


def merge_crossings(arm, val, d, I, J, theta, value) -> None:
    """Record crossings of the grid edge from node ``(I, J)`` in direction ``d`` at fraction ``theta``
    with Dirichlet ``value``, keeping the nearest crossing per node and direction (in place)."""
    np.minimum.at(arm[d], (I, J), theta)
    hit = arm[d][I, J] == theta
    val[d][I[hit], J[hit]] = np.broadcast_to(value, theta.shape)[hit]


@dataclass(frozen=True, eq=False)
class Band:
    """The band A_delta sampled on a grid: ``phi`` = sdf at the nodes, ``phi_dual`` at the cell centres
    ``(x0 + (i - 1/2) h, y0 + (j - 1/2) h)``, ``inside`` = band nodes, and for every band node and
    direction the arm fraction ``arm`` (inf: no crossing) to Gamma (``side`` 1) or Gamma_delta
    (``side`` 2)."""

    sdf: SDF
    grid: Grid
    width: float
    phi: np.ndarray
    phi_dual: np.ndarray
    inside: np.ndarray
    arm: np.ndarray
    side: np.ndarray


def make_band(sdf: SDF, obstacle_bbox, band_width: float, spacing: float) -> Band:
    """Sample the band: grid over the obstacle's bounding box padded by ``band_width + 4 spacing``; the
    Gamma / Gamma_delta crossings of each grid edge leaving the band are found by bisection of ``sdf``."""
    w, h = float(band_width), float(spacing)
    grid = Grid.around(tuple(float(v) for v in obstacle_bbox), w + 4 * h, h)

    def sample(points, shape):
        phi = np.asarray(sdf(points), dtype=float).reshape(shape)
        phi[np.abs(phi) < _SNAP * h] = 0.0
        phi[np.abs(phi - w) < _SNAP * h] = w
        return phi

    phi = sample(grid.points(), (grid.nx, grid.ny))
    phi_dual = sample(grid.points(-0.5, 1), (grid.nx + 1, grid.ny + 1))
    inside = (phi > 0) & (phi < w)
    if inside[[0, -1], :].any() or inside[:, [0, -1]].any():
        raise ValueError("the band reaches the grid edge: obstacle_bbox does not contain the obstacle")
    arm = np.full((4, grid.nx, grid.ny), np.inf)
    side = np.zeros((4, grid.nx, grid.ny), dtype=np.int8)
    for d, (di, dj) in enumerate(DIRS):
        nb = neighbour(phi, di, dj, np.nan)
        for code, level, mask in ((1, 0.0, inside & (nb <= 0)), (2, w, inside & (nb >= w))):
            I, J = np.nonzero(mask)
            p = np.stack([grid.x0 + h * I, grid.y0 + h * J], axis=-1)
            positive = phi[I, J] > level
            lo, hi = np.zeros(I.size), np.ones(I.size)
            for _ in range(_BISECTIONS):
                mid = 0.5 * (lo + hi)
                fm = np.asarray(sdf(p + (mid * h)[:, None] * np.array([di, dj])), dtype=float) - level
                same = (fm > 0) == positive
                lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
            arm[d, I, J] = np.maximum(0.5 * (lo + hi), _SNAP)
            side[d, I, J] = code
    return Band(sdf, grid, w, phi, phi_dual, inside, arm, side)


def solve_dirichlet(band: Band, inner: float, outer: float, interfaces=()) -> tuple:
    """Shortley-Weller solve of Laplace's equation on the band nodes: ``inner`` on Gamma, ``outer`` on
    Gamma_delta, plus interior Dirichlet ``interfaces`` given as ``(arm, val)`` arrays like
    :func:`merge_crossings` fills. Returns ``(u, arm, val)``, ``u`` NaN off the band.

    Unequal-arm 5-point stencil, per axis: u_xx ~ 2/(a_E + a_W) [(u_E - u_p)/a_E - (u_p - u_W)/a_W]."""
    arm = band.arm.copy()
    val = np.where(band.side == 1, float(inner), float(outer))
    for arm_i, val_i in interfaces:
        closer = arm_i < arm
        arm, val = np.where(closer, arm_i, arm), np.where(closer, val_i, val)
    I, J = np.nonzero(band.inside)
    length = np.where(np.isfinite(arm[:, I, J]), arm[:, I, J], 1.0) * band.grid.h
    coef = [2.0 / (length[d] * (length[d] + length[d ^ 1])) for d in range(4)]
    u = assemble_and_solve(band.inside, arm, val, coef)
    return u, arm, val


def assemble_and_solve(unknown, arm, val, coef) -> np.ndarray:
    """Assemble sum_d coef_d (u_p - u_d) = 0 (u_d = Dirichlet value where direction d is crossed, else the
    neighbour unknown) as a CSR matrix and solve with ``spsolve``. Connected pieces with no Dirichlet
    data (singular: pure Neumann) are left NaN."""
    import scipy.sparse as sp
    from scipy.sparse.csgraph import connected_components
    from scipy.sparse.linalg import spsolve

    nx, ny = unknown.shape
    idx = np.full((nx, ny), -1)
    I, J = np.nonzero(unknown)
    n = I.size
    idx[I, J] = np.arange(n)
    diag, rhs, dirichlet = np.zeros(n), np.zeros(n), np.zeros(n, dtype=bool)
    rows, cols, data = [], [], []
    for d, (di, dj) in enumerate(DIRS):
        c = coef[d]
        crossed = np.isfinite(arm[d, I, J]) & (c > 0)
        diag += c
        rhs[crossed] += c[crossed] * val[d, I, J][crossed]
        dirichlet |= crossed
        link = ~crossed & (c > 0)
        nb = idx[I[link] + di, J[link] + dj]
        if (nb < 0).any():
            raise RuntimeError("internal error: a stencil reaches a node with no unknown")
        rows.append(np.nonzero(link)[0])
        cols.append(nb)
        data.append(-c[link])
    offdiag = sp.csr_matrix(
        (np.ones(sum(r.size for r in rows)), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
    )
    _, label = connected_components(offdiag, directed=False)
    keep = np.isin(label, np.unique(label[dirichlet]))
    rows, cols, data = rows + [np.arange(n)], cols + [np.arange(n)], data + [diag]
    A = sp.csr_matrix((np.concatenate(data), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n))
    sub = np.nonzero(keep)[0]
    u = np.full((nx, ny), np.nan)
    u[I[sub], J[sub]] = spsolve(A[sub][:, sub].tocsc(), rhs[sub])
    return u


def nodal_gradient(u: np.ndarray, arm: np.ndarray, val: np.ndarray, h: float) -> np.ndarray:
    """Gradient ``(nx, ny, 2)`` at the solved nodes: per axis the second-order unequal-arm 3-point formula
    u' ~ [a_W^2 (u_E - u_p) + a_E^2 (u_p - u_W)] / (a_E a_W (a_E + a_W)), using the Dirichlet value at a
    crossing as the arm's end; one-sided where a neighbour is missing. NaN where ``u`` is."""
    g = np.full(u.shape + (2,), np.nan)
    ends = []
    for d, (di, dj) in enumerate(DIRS):
        crossed = np.isfinite(arm[d])
        ends.append((np.where(crossed, val[d], neighbour(u, di, dj, np.nan)), np.where(crossed, arm[d], 1.0) * h))
    for axis in (0, 1):
        (up, ap), (um, am) = ends[2 * axis], ends[2 * axis + 1]
        fp, fm = np.isfinite(up), np.isfinite(um)
        with np.errstate(invalid="ignore"):
            both = (am**2 * (up - u) + ap**2 * (u - um)) / (ap * am * (ap + am))
            g[..., axis] = np.where(fp & fm, both, np.where(fp, (up - u) / ap, (u - um) / am))
    g[~np.isfinite(u)] = np.nan
    return g


def extend(u: np.ndarray, g: np.ndarray, h: float, layers: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Extend ``u`` and ``g`` by ``layers`` rings of nodes (8-neighbourhood) beyond where they are defined:
    ``g`` by the mean of the defined neighbours, ``u`` by the mean of their first-order Taylor
    extrapolations, so that bilinear interpolation is defined up to and across Gamma and Gamma_delta."""
    u, g = u.copy(), g.copy()
    for _ in range(layers):
        ok = np.isfinite(u) & np.isfinite(g).all(axis=-1)
        su, sg, cnt = np.zeros_like(u), np.zeros_like(g), np.zeros_like(u)
        for di in (-1, 0, 1):
            for dj in (-1, 0, 1):
                if di or dj:
                    m = neighbour(ok, di, dj, False)
                    nu, ng = neighbour(u, di, dj, np.nan), neighbour(g, di, dj, np.nan)
                    su += np.where(m, nu - h * (di * ng[..., 0] + dj * ng[..., 1]), 0.0)
                    sg += np.where(m[..., None], ng, 0.0)
                    cnt += m
        new = ~ok & (cnt > 0)
        u[new], g[new] = su[new] / cnt[new], sg[new] / cnt[new][:, None]
    return u, g


@dataclass(frozen=True, eq=False)
class GriddedField:
    """A solved potential V on the grid with its gradient, bilinearly interpolated (picklable).

    ``evaluate(points (B, 2)) -> (values (B,), unit_vectors (B, 2), inside_band (B,))``: ``values`` is V,
    ``unit_vectors`` is ``direction * grad V / |grad V|``, both zero where the field is not defined (beyond
    the two ghost rings around the band or off the grid) or, for the vectors, where grad V = 0;
    ``inside_band`` is ``0 < sdf < band_width`` (sdf interpolated from the grid) where defined.

    The interpolation of (V, grad V, sdf) is written against the array namespace (:mod:`pfnav.arrays`: numpy
    eagerly, jax.numpy inside the compiled engine) and does what
    ``scipy.interpolate.RegularGridInterpolator(method="linear", fill_value=nan)`` does, operation for
    operation (:meth:`interpolator` is that scipy object, kept as the reference the tests compare with).
    ``table`` (nx, ny, 4) and ``axes`` (the node coordinates) are built once and rebuilt after unpickling.
    The numpy path keeps a one-entry memo of :meth:`evaluate` (outside the instance, so that the compiled
    engine, which passes every array attribute into its program, does not see it)."""

    grid: Grid
    values: np.ndarray
    gradient: np.ndarray
    phi: np.ndarray
    band_width: float
    direction: float = 1.0
    name: str = ""
    table: np.ndarray = field(init=False, repr=False, compare=False)
    axes: tuple = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        table = np.concatenate([self.values[..., None], self.gradient, self.phi[..., None]], axis=-1)
        object.__setattr__(self, "table", table)
        object.__setattr__(self, "axes", (self.grid.x, self.grid.y))

    def __getstate__(self):
        return {k: v for k, v in self.__dict__.items() if k not in ("table", "axes")}

    def __setstate__(self, state):
        self.__dict__.update(state)
        self.__post_init__()

    def interpolator(self) -> RegularGridInterpolator:
        """scipy's interpolant of ``(V, dV/dx, dV/dy, sdf)``, NaN outside the grid: the reference that
        :meth:`_interpolate` reproduces (tests/fields/test_harmonic.py)."""
        from scipy.interpolate import RegularGridInterpolator

        return RegularGridInterpolator(self.axes, self.table, method="linear", bounds_error=False,
                                       fill_value=np.nan)

    def _interpolate(self, points):
        """Bilinear interpolation of ``table`` at ``points (N, 2)``, NaN off the grid: the cell is the
        interval ``axis[i] <= x < axis[i + 1]`` (the last one closed), the weights and the order of the four
        products and sums are those of scipy's ``RegularGridInterpolator._evaluate_linear``."""
        xp = namespace(points)
        table = self.table
        index, fraction = [], []
        for axis, coordinate in zip(self.axes, (points[:, 0], points[:, 1]), strict=True):
            i = xp.clip(xp.searchsorted(axis, coordinate, side="right") - 1, 0, axis.shape[0] - 2)
            index.append(i)
            fraction.append((coordinate - axis[i]) / (axis[i + 1] - axis[i]))
        (i, j), (tx, ty) = index, fraction
        out = table[i, j] * ((1 - tx) * (1 - ty))[:, None]
        out = out + table[i, j + 1] * ((1 - tx) * ty)[:, None]
        out = out + table[i + 1, j] * (tx * (1 - ty))[:, None]
        out = out + table[i + 1, j + 1] * (tx * ty)[:, None]
        (x, y), (ax, ay) = (points[:, 0], points[:, 1]), self.axes
        outside = (x < ax[0]) | (x > ax[-1]) | (y < ay[0]) | (y > ay[-1])
        return xp.where(outside[:, None], xp.nan, out)

    def evaluate(self, points):
        """See the class docstring. Eagerly the last call's result is kept: several control terms evaluate
        the same field at the same points in one step, and get the same (read-only) arrays back."""
        xp = namespace(points)
        if xp is not np:
            return self._evaluate(points.reshape(-1, 2))
        points = np.asarray(points, dtype=float).reshape(-1, 2)
        last = _LAST.get(self)
        if last is not None and last[0].shape == points.shape and np.array_equal(last[0], points):
            return last[1]
        result = self._evaluate(points)
        for array in result:
            array.setflags(write=False)
        _LAST[self] = (points.copy(), result)
        return result

    def _evaluate(self, points):
        out = self._interpolate(points)
        xp = namespace(out)
        v, g, phi = out[:, 0], out[:, 1:3], out[:, 3]
        defined = xp.isfinite(v) & xp.all(xp.isfinite(g), axis=-1)
        norm = xp.hypot(g[:, 0], g[:, 1])
        ok = defined & (norm > 0)
        unit = xp.where(ok[:, None], (self.direction / xp.where(ok, norm, 1.0))[:, None] * g, 0.0)
        return xp.where(defined, v, 0.0), unit, defined & (phi > 0) & (phi < self.band_width)


_LAST: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # GriddedField -> (points, evaluate's result)


def field_from_solution(band: Band, u, arm, val, direction: float, name: str) -> GriddedField:
    """Gradient at the solved nodes, two ghost rings, then a :class:`GriddedField`."""
    values, gradient = extend(u, nodal_gradient(u, arm, val, band.grid.h), band.grid.h)
    return GriddedField(band.grid, values, gradient, band.phi, band.width, direction, name)


def normal_field(band: Band, C: float = 1.0) -> GriddedField:
    """Eq 6: V1n harmonic in the band, ``C`` on Gamma, 0 on Gamma_delta. Returns V1n with ``direction = -1``:
    its unit vectors -grad V1n / |grad V1n| point OUT of the obstacle (the paper's Q_n is the opposite)."""
    u, arm, val = solve_dirichlet(band, C, 0.0)
    return field_from_solution(band, u, arm, val, -1.0, "V1n")


def lac_strength(v1n, C: float = 1.0):
    """Eq 9, V2t = min(1, 2 V1n / C) exactly (see the module docstring)."""
    xp = namespace(v1n)
    return xp.minimum(1.0, 2.0 * xp.asarray(v1n) / C)

"""Flow lines of the normal field and the fields built on them (paper ``vector_potential``, eqs 7-8), plus
the solve-once-per-process cache of all band fields.

Eq 8 (LAC basis field), the reading taken here (the printed BCs are garbled): trace rho_r and rho_n from
xi_r (in Gamma_T) and xi_n (in Gamma_o) along the outward normal (the paper's q' = -Q_n) from Gamma to
Gamma_delta. V1t is harmonic in the band minus the two lines, V1t = 0 on rho_n and V1t = C on rho_r
(the same value on both sides of each line), dV1t/dn = 0 on Gamma and Gamma_delta; Q_t = grad V1t /
|grad V1t| (``direction = +1``). The two lines cut the annulus-like band into two pieces; in each piece
V1t rises from 0 on rho_n to C on rho_r, so Q_t leaves rho_n in both directions and runs into rho_r from
both sides: the LAC drives the motion from the trapping part toward xi_r around whichever side of the
obstacle the robot is on (V1t is continuous, grad V1t flips across each line). Because the lines are flow
lines of V1n (level sets of its harmonic conjugate psi) and Gamma, Gamma_delta are level sets of V1n,
V1t is an affine function of psi in each piece, so Q_t is exactly orthogonal to Q_n everywhere in the band.

Discretisation: the lines are polylines (dense output of ``solve_ivp``, steps h/4, extended 2h into the
obstacle and 2h past Gamma_delta); each grid edge crossing a line gets a Shortley-Weller Dirichlet arm;
the Neumann boundaries use the cut-cell finite-volume scheme of :func:`solve_mixed`. Within about
one cell of rho_r / rho_n the interpolated Q_t mixes the two sides (the exact field is discontinuous).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .harmonic import (
    DIRS,
    Band,
    Grid,
    GriddedField,
    assemble_and_solve,
    field_from_solution,
    make_band,
    merge_crossings,
    neighbour,
    normal_field,
    solve_dirichlet,
)


def project_to_level(sdf, point, level: float = 0.0, iterations: int = 20) -> np.ndarray:
    """Newton projection of ``point`` onto ``{sdf = level}`` (numerical sdf gradient)."""
    p = np.asarray(point, dtype=float).copy()
    step = 1e-7
    for _ in range(iterations):
        f = float(sdf(p[None])[0]) - level
        if abs(f) < 1e-13:
            break
        grad = [sdf(np.stack([p + e, p - e]))[[0, 1]] for e in np.eye(2) * step]
        g = np.array([float(a - b) for a, b in grad]) / (2 * step)
        p -= f * g / max(float(g @ g), 1e-300)
    return p


def trace_flow_line(band: Band, normal: GriddedField, start) -> np.ndarray:
    """The flow line rho of eq 8 from ``start`` (projected onto Gamma) along the outward unit normal field
    to Gamma_delta (``solve_ivp`` RK45, terminal event sdf = band_width). Returns a polyline ``(M, 2)``
    with vertices h/4 apart, extended by 2h into the obstacle and 2h beyond Gamma_delta."""
    from scipy.integrate import solve_ivp

    h, w, sdf = band.grid.h, band.width, band.sdf
    xi = project_to_level(sdf, start, 0.0)

    def hit(t, p):
        return float(sdf(p[None])[0]) - w

    hit.terminal, hit.direction = True, 1.0
    sol = solve_ivp(
        lambda t, p: normal.evaluate(p[None])[1][0],
        (0.0, 4 * w + 40 * h),
        xi,
        max_step=h,
        rtol=1e-7,
        atol=1e-10,
        events=hit,
        dense_output=True,
    )
    if sol.t_events[0].size == 0:
        raise RuntimeError(f"the flow line from {tuple(xi)} does not reach the band's outer boundary")
    tau = float(sol.t_events[0][0])
    line = sol.sol(np.linspace(0.0, tau, int(np.ceil(tau / (0.25 * h))) + 1)).T
    inward = line[0] - line[1]
    outward = line[-1] - line[-2]
    ext = np.arange(1, 9)[:, None] * 0.25 * h
    head = line[0] + ext[::-1] * inward / np.linalg.norm(inward)
    tail = line[-1] + ext * outward / np.linalg.norm(outward)
    return np.vstack([head, line, tail])


def polyline_crossings(grid: Grid, line: np.ndarray, value: float, arm, val, theta_min: float = 1e-6):
    """Record (in place, via ``merge_crossings``) where the grid edges cross a polyline whose segments are
    shorter than one cell, as Dirichlet arms carrying ``value``."""
    c = (np.asarray(line) - [grid.x0, grid.y0]) / grid.h
    a, b = c[:-1], c[1:]
    for axis in (0, 1):  # axis 0: grid lines x = const (vertical edges), 1: y = const (horizontal edges)
        k = np.floor(np.maximum(a[:, axis], b[:, axis]))
        cross = np.floor(np.minimum(a[:, axis], b[:, axis])) < k
        s = (k[cross] - a[cross, axis]) / (b[cross, axis] - a[cross, axis])
        other = a[cross, 1 - axis] + s * (b[cross, 1 - axis] - a[cross, 1 - axis])
        lo = np.floor(other)
        t = other - lo
        k, lo = k[cross].astype(int), lo.astype(int)
        n_along, n_across = (grid.ny, grid.nx) if axis == 0 else (grid.nx, grid.ny)
        ok = (k >= 0) & (k < n_across) & (lo >= 0) & (lo + 1 < n_along)
        k, lo, t = k[ok], lo[ok], t[ok]
        fwd, back = (2, 3) if axis == 0 else (0, 1)  # along the edge: N/S or E/W
        ij_lo = (k, lo) if axis == 0 else (lo, k)
        ij_hi = (k, lo + 1) if axis == 0 else (lo + 1, k)
        merge_crossings(arm, val, fwd, *ij_lo, np.maximum(t, theta_min), value)
        merge_crossings(arm, val, back, *ij_hi, np.maximum(1.0 - t, theta_min), value)


def band_pieces(mask: np.ndarray, arm_cut: np.ndarray) -> np.ndarray:
    """Label the connected pieces of the nodes in ``mask`` when grid edges crossing a cut are removed
    (-1 outside ``mask``)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    nx, ny = mask.shape
    idx = np.arange(nx * ny).reshape(nx, ny)
    rows, cols = [], []
    for d in (0, 2):  # E and N edges cover every edge once
        di, dj = DIRS[d]
        link = mask[: nx - di, : ny - dj] & mask[di:, dj:] & ~np.isfinite(arm_cut[d, : nx - di, : ny - dj])
        rows.append(idx[: nx - di, : ny - dj][link])
        cols.append(idx[di:, dj:][link])
    r, c = np.concatenate(rows), np.concatenate(cols)
    _, label = connected_components(coo_matrix((np.ones(r.size), (r, c)), shape=(nx * ny,) * 2), directed=False)
    return np.where(mask, label.reshape(nx, ny), -1)


def solve_mixed(band: Band, arm: np.ndarray, val: np.ndarray) -> np.ndarray:
    """Finite-volume solve with homogeneous Neumann on Gamma and Gamma_delta and Dirichlet data on interior
    curves (``arm``, ``val`` as :func:`harmonic.merge_crossings` fills), after Ng, Min & Gibou
    (J. Comput. Phys. 2009): the dual cell of node p is cut by the band; the flux through each dual face is
    ``f (u_q - u_p) / h`` times the face length ``h`` where ``f`` is the face's fraction inside the band
    (sdf linear along the face); no flux crosses Gamma / Gamma_delta. A face whose grid edge p-q crosses a
    Dirichlet curve at fraction theta carries ``f (g - u_p) / theta``. Unknowns are all nodes with a
    positive face fraction (so one layer of nodes just outside the band gets values). Returns ``u``."""
    pd = band.phi_dual
    corners = (  # the two ends of the E, W, N, S dual faces of node (i, j)
        (pd[1:, :-1], pd[1:, 1:]),
        (pd[:-1, :-1], pd[:-1, 1:]),
        (pd[:-1, 1:], pd[1:, 1:]),
        (pd[:-1, :-1], pd[1:, :-1]),
    )
    frac = np.stack([_inside_fraction(a, b, band.width) for a, b in corners])
    unknown = (frac > 0).any(axis=0)
    if unknown[[0, -1], :].any() or unknown[:, [0, -1]].any():
        raise ValueError("the band reaches the grid edge")
    I, J = np.nonzero(unknown)
    coef = [frac[d, I, J] / np.where(np.isfinite(arm[d, I, J]), arm[d, I, J], 1.0) for d in range(4)]
    return assemble_and_solve(unknown, arm, val, coef)


def _inside_fraction(a: np.ndarray, b: np.ndarray, w: float) -> np.ndarray:
    """Fraction of a segment on which ``0 < phi < w``, ``phi`` linear from ``a`` to ``b``."""
    with np.errstate(divide="ignore", invalid="ignore"):
        s0, s1 = -a / (b - a), (w - a) / (b - a)
        frac = np.minimum(np.maximum(s0, s1), 1.0) - np.maximum(np.minimum(s0, s1), 0.0)
    constant = np.where((a > 0) & (a < w), 1.0, 0.0)
    return np.where(a == b, constant, np.clip(np.nan_to_num(frac), 0.0, 1.0))


def tangent_field(band: Band, normal: GriddedField, xi_r, xi_n, C: float = 1.0):
    """Eq 8: V1t = 0 on rho_n, C on rho_r, Neumann on Gamma and Gamma_delta. Returns
    ``(field, rho_r, rho_n)``; the field's unit vectors +grad V1t/|grad V1t| flow from rho_n to rho_r."""
    grid = band.grid
    rho_r, rho_n = trace_flow_line(band, normal, xi_r), trace_flow_line(band, normal, xi_n)
    arm = np.full((4, grid.nx, grid.ny), np.inf)
    val = np.zeros_like(arm)
    polyline_crossings(grid, rho_n, 0.0, arm, val)
    polyline_crossings(grid, rho_r, float(C), arm, val)
    u = solve_mixed(band, arm, val)
    return field_from_solution(band, u, arm, val, 1.0, "V1t"), rho_r, rho_n


def strength_field(
    band: Band, normal: GriddedField | None = None, C: float = 1.0, clamp_ends=None, clamp_point=None
) -> GriddedField:
    """Eq 7, V2n: harmonic, 1 on Gamma, 0 on Gamma_delta (``direction = -1``, like V1n). With
    ``clamp_ends = (a, b)`` (two points of Gamma bounding the trapping part Gamma_o) and ``clamp_point`` (a
    point of Gamma_o, e.g. xi_n), V2n = -1 is added on the trapping part of Gamma' = {V1n = C/2}: the part
    inside the piece of the band, cut by the flow lines from a and b, that holds the flow line from
    ``clamp_point``. ``normal`` (V1n with boundary value ``C``) is needed only for the clamp."""
    interfaces = []
    if clamp_ends is not None:
        if normal is None or clamp_point is None:
            raise ValueError("the clamp needs the normal field (V1n) and a clamp_point in Gamma_o")
        grid = band.grid
        arm_cut = np.full((4, grid.nx, grid.ny), np.inf)
        for end in clamp_ends:
            polyline_crossings(grid, trace_flow_line(band, normal, end), 0.0, arm_cut, np.zeros_like(arm_cut))
        label = band_pieces(band.inside, arm_cut)
        ref = trace_flow_line(band, normal, clamp_point)
        mid = ref[len(ref) // 2]
        i, j = np.rint((mid - [grid.x0, grid.y0]) / grid.h).astype(int)
        if label[i, j] < 0:
            raise RuntimeError("clamp_point's flow line leaves the band's nodes")
        piece = label == label[i, j]
        s = np.where(piece, normal.values - 0.5 * C, np.nan)
        arm = np.full_like(arm_cut, np.inf)
        val = np.full_like(arm_cut, -1.0)
        for d, (di, dj) in enumerate(DIRS):
            nb = neighbour(s, di, dj, np.nan)
            with np.errstate(invalid="ignore", divide="ignore"):
                cross = np.isfinite(s) & np.isfinite(nb) & ((s > 0) != (nb > 0))
                arm[d][cross] = np.maximum(s[cross] / (s[cross] - nb[cross]), 1e-9)
        interfaces.append((arm, val))
    u, arm, val = solve_dirichlet(band, 1.0, 0.0, interfaces)
    return field_from_solution(band, u, arm, val, -1.0, "V2n")


@dataclass(frozen=True, eq=False)
class BandFields:
    """All fields of one obstacle's band (picklable). ``tangent``, ``rho_r``, ``rho_n`` are None unless
    xi_r and xi_n were given; ``strength`` is the clamped V2n, None unless clamp_ends were given (without
    the clamp V2n = V1n / C: use ``normal``)."""

    band_width: float
    spacing: float
    C: float
    normal: GriddedField
    tangent: GriddedField | None = None
    strength: GriddedField | None = None
    rho_r: np.ndarray | None = None
    rho_n: np.ndarray | None = None


def solve_band_fields(
    sdf,
    obstacle_bbox,
    band_width: float,
    spacing: float,
    C: float = 1.0,
    xi_r=None,
    xi_n=None,
    clamp_ends=None,
) -> BandFields:
    """Solve eq 6, and eq 8 if ``xi_r`` and ``xi_n`` are given, and the clamped eq 7 if ``clamp_ends``
    are given (its clamp point is ``xi_n``)."""
    band = make_band(sdf, obstacle_bbox, band_width, spacing)
    normal = normal_field(band, C)
    tangent = rho_r = rho_n = strength = None
    if xi_r is not None and xi_n is not None:
        tangent, rho_r, rho_n = tangent_field(band, normal, xi_r, xi_n, C)
    if clamp_ends is not None:
        strength = strength_field(band, normal, C, clamp_ends, xi_n)
    return BandFields(band.width, band.grid.h, float(C), normal, tangent, strength, rho_r, rho_n)


_CACHE: dict = {}


def _point(p):
    return None if p is None else tuple(float(v) for v in p)


def _bbox_of(shape):
    """Bounding box of a shape object by duck typing (xmin..ymax, center + radius, or vertices)."""
    if all(hasattr(shape, a) for a in ("xmin", "xmax", "ymin", "ymax")):
        return (shape.xmin, shape.xmax, shape.ymin, shape.ymax)
    if hasattr(shape, "center") and hasattr(shape, "radius"):
        (cx, cy), r = shape.center, shape.radius
        return (cx - r, cx + r, cy - r, cy + r)
    if hasattr(shape, "vertices"):
        v = np.asarray(shape.vertices, dtype=float)
        return (v[:, 0].min(), v[:, 0].max(), v[:, 1].min(), v[:, 1].max())
    return None


def cached_band_fields(
    geometry,
    band_width: float,
    spacing: float,
    C: float = 1.0,
    xi_r=None,
    xi_n=None,
    clamp_ends=None,
    sdf=None,
    obstacle_bbox=None,
) -> BandFields:
    """:func:`solve_band_fields`, solved once per process for each parameter set (module-level dict).

    The key is ``geometry`` plus every numeric parameter. ``geometry`` is a hashable obstacle description:
    a hashable shape (e.g. a frozen ``pfnav.obstacles.shapes`` spec) with a ``signed_distance`` method, or
    a hashable sdf callable; or any hashable key when ``sdf`` is given (``sdf`` is NOT part of the key, so
    ``geometry`` must identify it). ``obstacle_bbox`` = (xmin, xmax, ymin, ymax) is inferred from
    xmin/xmax/ymin/ymax, center/radius or vertices attributes when not given."""
    ends = None if clamp_ends is None else tuple(_point(e) for e in clamp_ends)
    bbox = None if obstacle_bbox is None else tuple(float(v) for v in obstacle_bbox)
    key = (geometry, float(band_width), float(spacing), float(C), _point(xi_r), _point(xi_n), ends, bbox)
    if key not in _CACHE:
        if sdf is None:
            sdf = geometry.signed_distance if hasattr(geometry, "signed_distance") else geometry
        bbox = _bbox_of(geometry) if bbox is None else bbox
        if bbox is None or not callable(sdf):
            raise ValueError(f"need a signed distance and a bounding box for {geometry!r}")
        _CACHE[key] = solve_band_fields(sdf, bbox, band_width, spacing, C, xi_r, xi_n, clamp_ends)
    return _CACHE[key]


def clear_cache() -> None:
    _CACHE.clear()

"""Verification of the band fields of paper ``vector_potential`` (eqs 6-8): closed-form annulus solutions,
grid-refinement orders, harmonicity, unit norm, orthogonality, and the Example-2 rectangle."""

from __future__ import annotations

import pickle
import time
from dataclasses import dataclass

import numpy as np
import pytest

from pfnav.fields.flowlines import (
    cached_band_fields,
    clear_cache,
    project_to_level,
    solve_band_fields,
    strength_field,
    tangent_field,
)
from pfnav.fields.harmonic import DIRS, lac_strength, make_band, neighbour, normal_field


@dataclass(frozen=True)
class Circle:
    """Test helper: exact signed distance to a disc (hashable, like the lead's frozen shape specs)."""

    cx: float
    cy: float
    radius: float

    @property
    def center(self):
        return (self.cx, self.cy)

    def signed_distance(self, points):
        p = np.asarray(points, dtype=float)
        return np.hypot(p[..., 0] - self.cx, p[..., 1] - self.cy) - self.radius


@dataclass(frozen=True)
class Rect:
    """Test helper: exact signed distance to an axis-aligned rectangle."""

    xmin: float
    xmax: float
    ymin: float
    ymax: float

    def signed_distance(self, points):
        p = np.asarray(points, dtype=float)
        c = np.array([self.xmin + self.xmax, self.ymin + self.ymax]) / 2
        q = np.abs(p - c) - np.array([self.xmax - self.xmin, self.ymax - self.ymin]) / 2
        return np.linalg.norm(np.maximum(q, 0.0), axis=-1) + np.minimum(q.max(axis=-1), 0.0)


def orders(errors):
    errors = np.asarray(errors)
    return np.log2(errors[:-1] / errors[1:])


def worst_orthogonality_deg(normal, tangent, points):
    """Largest deviation from 90 deg of the angle between Q_n and Q_t at ``points``."""
    qn, qt = normal.evaluate(points)[1], tangent.evaluate(points)[1]
    return float(np.max(np.degrees(np.arcsin(np.clip(np.abs(np.sum(qn * qt, axis=1)), 0.0, 1.0)))))


# ---------------------------------------------------------------- annulus: closed forms
CIRCLE = Circle(0.3, -0.2, 0.5)  # off-centre so that the grid cuts the circle irregularly
R_IN, R_OUT, C = 0.5, 1.0, 2.0
ANG_R, ANG_N = -0.5, 2.0  # xi_r and xi_n on the circle; the two pieces have unequal angular widths
SPACINGS = (0.04, 0.02, 0.01)


def polar(points):
    p = np.asarray(points) - [CIRCLE.cx, CIRCLE.cy]
    theta = np.arctan2(p[..., 1], p[..., 0])
    return np.hypot(p[..., 0], p[..., 1]), np.where(theta < ANG_R, theta + 2 * np.pi, theta)


def exact_v1n(points):
    return C * np.log(polar(points)[0] / R_OUT) / np.log(R_IN / R_OUT)


def exact_v1t(points):
    """V1t = 0 on rho_n (theta = ANG_N), C on rho_r (theta = ANG_R), linear in theta in each piece."""
    _, th = polar(points)
    return C * np.where(th < ANG_N, (ANG_N - th) / (ANG_N - ANG_R), (th - ANG_N) / (ANG_R + 2 * np.pi - ANG_N))


def distance_to_cuts(points):
    rho, th = polar(points)
    return rho * np.min(np.abs(th[..., None] - np.array([ANG_R, ANG_N, ANG_R + 2 * np.pi])), axis=-1)


@pytest.fixture(scope="module")
def annulus():
    out = []
    for h in SPACINGS:
        band = make_band(CIRCLE.signed_distance, (-0.2, 0.8, -0.7, 0.3), R_OUT - R_IN, h)
        normal = normal_field(band, C)
        xi_r = (CIRCLE.cx + R_IN * np.cos(ANG_R), CIRCLE.cy + R_IN * np.sin(ANG_R))
        xi_n = (CIRCLE.cx + R_IN * np.cos(ANG_N), CIRCLE.cy + R_IN * np.sin(ANG_N))
        tangent, _, _ = tangent_field(band, normal, xi_r, xi_n, C)
        nodes = band.grid.points().reshape(band.grid.nx, band.grid.ny, 2)
        out.append((h, band, normal, tangent, nodes))
    return out


def test_annulus_normal_field_second_order(annulus):
    """Eq 6 on the annulus vs V = C ln(rho/rho_out)/ln(rho_in/rho_out). Shortley-Weller is O(h^2) in the max
    norm; the observed order fluctuates by a few percent with how the circles cut the grid, so we ask for
    > 1.8 (a staircase treatment of the curved boundaries would give ~1)."""
    err_v, err_g = [], []
    for _h, band, normal, _, nodes in annulus:
        m = band.inside
        err_v.append(np.abs(normal.values[m] - exact_v1n(nodes[m])).max())
        exact_grad = C / np.log(R_OUT / R_IN) / polar(nodes[m])[0]
        err_g.append(np.abs(np.linalg.norm(normal.gradient[m], axis=1) - exact_grad).max())
    print(f"\nV1n max errors {np.array(err_v)}, orders {orders(err_v)}")
    print(f"|grad V1n| max errors {np.array(err_g)}, orders {orders(err_g)}")
    assert np.all(orders(err_v) > 1.8)
    assert err_v[-1] < 5e-5
    assert np.all(orders(err_g) > 1.5)  # nodal gradients: unequal-arm 3-point formula, second order too


def test_annulus_tangent_field_converges(annulus):
    """Eq 8 on the annulus with two radial cuts: V1t is linear in the polar angle in each piece. The
    cut-cell finite-volume Neumann treatment is second order in the solution, but its error constant
    depends on the cut-cell shapes, which change irregularly with h: we ask for > 1.5 per refinement."""
    err = [np.abs(t.values[b.inside] - exact_v1t(x[b.inside])).max() for _, b, _, t, x in annulus]
    print(f"\nV1t max errors {np.array(err)}, orders {orders(err)}")
    assert np.all(orders(err) > 1.5)
    assert err[-1] < 1e-4 * C


def test_annulus_orthogonality_and_unit_norm(annulus):
    """The exact Q_t is azimuthal, so orthogonal to Q_n, everywhere off the cuts. The discrete gradients
    near Gamma / Gamma_delta are first-order accurate (one-sided differences at the Neumann boundary and
    constant extension into the ghost ring), so the deviation is O(h): we check < 1 deg at h = 0.02, that
    it halves (ratio < 0.65) under refinement, and report it. Points within 2h of a cut are excluded
    (there the interpolated field averages the two sides of a discontinuity)."""
    rng = np.random.default_rng(0)
    rho = np.sqrt(rng.uniform(R_IN**2, R_OUT**2, 20000))
    ang = rng.uniform(0, 2 * np.pi, rho.size)
    pts = np.stack([CIRCLE.cx + rho * np.cos(ang), CIRCLE.cy + rho * np.sin(ang)], axis=1)
    worst = []
    for h, _, normal, tangent, _ in annulus:
        sel = distance_to_cuts(pts) > 2 * h
        worst.append(worst_orthogonality_deg(normal, tangent, pts[sel]))
        for f in (normal, tangent):
            _, q, inside = f.evaluate(pts[sel])
            assert inside.mean() > 0.999
            assert np.abs(np.linalg.norm(q, axis=1) - 1).max() < 1e-9
        # Q_n points out of the disc, Q_t goes from the rho_n cut toward the rho_r cut
        _, qn, _ = normal.evaluate(pts[sel])
        radial = (pts[sel] - CIRCLE.center) / rho[sel, None]
        assert np.min(np.sum(qn * radial, axis=1)) > 0.999
        _, qt, _ = tangent.evaluate(pts[sel])
        azimuth = np.stack([-radial[:, 1], radial[:, 0]], axis=1)  # counter-clockwise
        th = polar(pts[sel])[1]
        expected = np.where(th < ANG_N, -1.0, 1.0)  # piece (ANG_R, ANG_N): clockwise toward ANG_R
        assert np.min(expected * np.sum(qt * azimuth, axis=1)) > 0.999
    print(f"\nworst |angle(Q_n, Q_t) - 90 deg| at h = {SPACINGS}: {np.round(worst, 3)}")
    assert worst[1] < 1.0
    assert worst[1] < 0.65 * worst[0] and worst[2] < 0.65 * worst[1]


def test_discrete_harmonic_residual(annulus):
    """At interior nodes (all four neighbours solved, no boundary or cut crossing, full dual faces) the
    solution satisfies the plain 5-point Laplace equation to round-off."""
    h, band, normal, tangent, _ = annulus[1]
    for f in (normal, tangent):
        v = np.where(band.inside, f.values, np.nan)
        lap = sum(neighbour(v, di, dj, np.nan) for di, dj in DIRS) - 4 * v
        interior = band.inside & np.isfinite(lap) & np.all(~np.isfinite(band.arm), axis=0)
        interior &= (band.phi > 2 * h) & (band.phi < band.width - 2 * h)
        if f is tangent:
            interior &= distance_to_cuts(band.grid.points().reshape(v.shape + (2,))) > 2 * h
        assert interior.sum() > 1000
        assert np.abs(lap[interior]).max() < 1e-11 * C


# ---------------------------------------------------------------- Example 2 rectangle
RECT = Rect(0.6, 6.0, 0.8, 1.2)
WIDTH, H = 0.4, 0.02
XI_R, XI_N = (2.0, 0.8), (2.0, 1.2)  # bottom face (toward a target below) and top face (trapping)
CLAMP = ((1.0, 1.2), (5.5, 1.2))  # ends of the trapping part Gamma_o on the top face


@pytest.fixture(scope="module")
def rect():
    clear_cache()
    t0 = time.perf_counter()
    fields = cached_band_fields(RECT, WIDTH, H, 1.0, XI_R, XI_N, CLAMP)
    elapsed = time.perf_counter() - t0
    print(f"\nrectangle band fields (w = {WIDTH}, h = {H}): solved in {elapsed:.3f} s")
    return fields, elapsed


def band_points(n=40000, seed=1):
    rng = np.random.default_rng(seed)
    p = np.stack([rng.uniform(0.0, 6.6, n), rng.uniform(0.2, 1.8, n)], axis=1)
    d = RECT.signed_distance(p)
    return p[(d > 0) & (d < WIDTH)]


def test_rectangle_normal_points_away(rect):
    fields, _ = rect
    faces = {  # mid-face point at half the band width, outward face normal
        "top": ((3.3, 1.4), (0, 1)),
        "bottom": ((3.3, 0.6), (0, -1)),
        "left": ((0.4, 1.0), (-1, 0)),
        "right": ((6.2, 1.0), (1, 0)),
    }
    for name, (p, n) in faces.items():
        _, q, inside = fields.normal.evaluate(np.array([p]))
        assert inside[0] and q[0] @ n > 0.999, name
    pts = band_points()
    step = 1e-6
    grad_sdf = np.stack([RECT.signed_distance(pts + e) - RECT.signed_distance(pts - e) for e in np.eye(2) * step], 1)
    _, q, _ = fields.normal.evaluate(pts)
    # outward everywhere; near the corners the harmonic normal legitimately differs from the sdf normal
    assert np.min(np.sum(q * grad_sdf / (2 * step), axis=1)) > 0.5


def test_rectangle_tangent_circulates(rect):
    """xi_n on top, xi_r on the bottom: the left piece flows left, down, right; the right piece flows
    right, down, left (both from rho_n toward rho_r)."""
    fields, _ = rect
    expected = {
        (1.2, 1.4): (-1, 0),
        (0.4, 1.0): (0, -1),
        (1.2, 0.6): (1, 0),
        (4.0, 1.4): (1, 0),
        (6.2, 1.0): (0, -1),
        (4.0, 0.6): (-1, 0),
    }
    _, q, inside = fields.tangent.evaluate(np.array(list(expected)))
    assert inside.all()
    assert np.all(np.sum(q * np.array(list(expected.values())), axis=1) > 0.99)
    v, _, _ = fields.tangent.evaluate(np.array([[2.0, 1.21], [2.0, 0.79], [0.4, 1.0]]))
    assert v[0] == pytest.approx(0.0, abs=1e-3) and v[1] == pytest.approx(1.0, abs=1e-3)
    assert 0.0 < v[2] < 1.0
    # the flow lines are the vertical segments x = 2 from the faces to Gamma_delta (+ 2h extensions)
    for rho, y0, y1 in ((fields.rho_r, 0.8, 0.4), (fields.rho_n, 1.2, 1.6)):
        assert np.abs(rho[:, 0] - 2.0).max() < 1e-4
        assert rho[8, 1] == pytest.approx(y0) and rho[-9, 1] == pytest.approx(y1, abs=1e-6)


def test_rectangle_orthogonality_and_finite(rect):
    """Off the reentrant corners of the band (where grad V1n ~ r^(-1/3) is singular and the FD gradients
    are least accurate) and off the cuts, Q_t is within 3 deg of orthogonal to Q_n at h = 0.02 (annulus
    test: O(h)); including the corners, within 15 deg."""
    fields, _ = rect
    pts = band_points()
    for f in (fields.normal, fields.tangent, fields.strength):
        v, q, _ = f.evaluate(pts)
        assert np.isfinite(v).all() and np.isfinite(q).all()
        assert np.abs(np.linalg.norm(q, axis=1) - 1).max() < 1e-9
    corners = np.array([[0.6, 0.8], [0.6, 1.2], [6.0, 0.8], [6.0, 1.2]])
    off_corner = np.min(np.linalg.norm(pts[:, None] - corners, axis=-1), axis=1) > 0.1
    off_cut = np.abs(pts[:, 0] - 2.0) > 2 * H
    worst_far = worst_orthogonality_deg(fields.normal, fields.tangent, pts[off_corner & off_cut])
    worst_all = worst_orthogonality_deg(fields.normal, fields.tangent, pts[off_cut])
    print(f"\nrectangle worst |angle - 90 deg|: {worst_far:.3f} off corners, {worst_all:.3f} near corners")
    assert worst_far < 3.0 and worst_all < 15.0


def test_rectangle_strength_fields(rect):
    """Eq 7: without the clamp V2n = V1n / C; with it V2n = -1 on Gamma' in the trapping (top) piece."""
    fields, _ = rect
    band = make_band(RECT.signed_distance, (0.6, 6.0, 0.8, 1.2), WIDTH, H)
    plain = strength_field(band)
    assert np.allclose(plain.values[band.inside], fields.normal.values[band.inside], atol=1e-12)
    v, _, _ = fields.strength.evaluate(np.array([[3.3, 1.4], [3.3, 0.6], [3.3, 1.22], [0.4, 1.0]]))
    assert v[0] == pytest.approx(-1.0, abs=1e-3)
    assert v[1] == pytest.approx(0.5, abs=1e-2)  # bottom face: barely affected
    assert v[2] > 0.5 and 0.0 < v[3] < 1.0
    assert np.allclose(lac_strength(np.array([0.0, 0.25, 0.5, 1.0])), [0.0, 0.5, 1.0, 1.0])


def test_pickle_cache_and_reference_interpolation(rect):
    fields, _ = rect
    pts = np.vstack([band_points(2000, seed=3), [[-5.0, 0.0], [3.3, 1.0], [3.3, 3.0]]])
    clone = pickle.loads(pickle.dumps(fields))
    for a, b in ((fields.normal, clone.normal), (fields.tangent, clone.tangent), (fields.strength, clone.strength)):
        for x, y in zip(a.evaluate(pts), b.evaluate(pts), strict=True):
            assert np.array_equal(x, y)
        ref = a.interpolator()(pts)
        fast = a._interpolate(pts)
        assert np.array_equal(np.isnan(ref), np.isnan(fast))
        assert np.nanmax(np.abs(ref - fast)) < 1e-12
    v, q, inside = fields.normal.evaluate(pts[-3:])  # off the grid / inside the obstacle / far away
    assert not inside.any() and np.all(q[[0, 2]] == 0) and np.all(v[[0, 2]] == 0)
    assert cached_band_fields(RECT, WIDTH, H, 1.0, XI_R, XI_N, CLAMP) is fields
    assert cached_band_fields(RECT, WIDTH, H, 1.0, list(XI_R), np.array(XI_N), CLAMP) is fields
    other = cached_band_fields(RECT, WIDTH, 0.05, 1.0, XI_R, XI_N)
    assert other is not fields and other.strength is None


def test_projection_and_errors():
    p = project_to_level(RECT.signed_distance, (2.0, 1.27))
    assert np.allclose(p, (2.0, 1.2), atol=1e-12)
    with pytest.raises(ValueError, match="grid edge"):
        make_band(RECT.signed_distance, (0.6, 3.0, 0.8, 1.2), WIDTH, H)
    fields = solve_band_fields(CIRCLE.signed_distance, (-0.2, 0.8, -0.7, 0.3), 0.3, 0.05, 1.0, (0.3, -0.9), (0.3, 0.6))
    assert fields.tangent is not None and fields.strength is None

"""An arc-length coordinate along an obstacle's boundary, for the steering terms of vector_potential (eqs 5,
7-9): where along Gamma a point of the band lies, so that the LAC's direction (which way round the
obstacle, eq 8) and the clamp's extent (the trapping part Gamma_o, eq 7) can be given per sweep point as
arrays over the boundary instead of one field solve per target.

The loop is the offset curve {sdf = level} (level = half the band width: a smooth curve, rounded at the
corners of a polygon) sampled counter-clockwise and uniformly in arc length. A band point q is mapped to its
foot on that curve, q - (sdf(q) - level) n(q), n the sdf's unit gradient, then to the foot's arc
coordinate through the polar angle around the obstacle's centre. This needs a star-shaped obstacle (every
ray from the centre crosses the offset curve once): true for the disc, the rectangle and convex polygons.

Why the foot lines stand in for eq 8's flow lines: eq 8's V1t is affine in the harmonic conjugate of V1n in
each piece of the band, so its unit vector Q_t is the normal Q_n turned by +-90 deg, the sign set by the
piece (between the flow lines rho_n and rho_r). The flow lines of V1n are the normal lines of the boundary
wherever those are straight (along the faces); the two differ only inside a corner's fan, by less than a
cell of the solve (checked in tests/fields/test_boundary.py against the solved eq 8 field).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pfnav.arrays import namespace

_BISECTIONS = 60


@dataclass(frozen=True, eq=False)
class BoundaryLoop:
    """``points (K, 2)`` counter-clockwise on {sdf = level}, ``s (K,)`` their arc coordinate (uniform,
    spacing ``length / K``), ``normals``/``tangents (K, 2)`` the outward unit normal and the
    counter-clockwise unit tangent there."""

    points: np.ndarray
    s: np.ndarray
    normals: np.ndarray
    tangents: np.ndarray
    length: float
    level: float
    center: np.ndarray
    _angles: np.ndarray
    _angle_s: np.ndarray

    @property
    def size(self) -> int:
        return len(self.s)

    def coordinate(self, shape, q):
        """The arc coordinate in [0, length) of the foot of each point ``q (N, 2)`` on the loop (numpy or,
        inside the compiled engine, jax.numpy: :mod:`pfnav.arrays`). ``shape`` is a shape spec or its
        geometry."""
        xp = namespace(q)
        q = xp.asarray(q, dtype=float)
        geometry = getattr(shape, "geometry", shape)  # a spec's numerics (its own methods are numpy-only)
        foot = q - (geometry.signed_distance(q) - self.level)[:, None] * geometry.normal(q)
        angle = xp.mod(xp.arctan2(foot[:, 1] - self.center[1], foot[:, 0] - self.center[0]) - self._angles[0],
                       2 * np.pi) + self._angles[0]
        return xp.mod(xp.interp(angle, self._angles, self._angle_s), self.length)

    def index(self, shape, q):
        """The nearest sample's index for each point ``q (N, 2)``."""
        xp = namespace(q)
        return xp.rint(self.coordinate(shape, q) / (self.length / self.size)).astype(int) % self.size

    def nearest(self, point) -> int:
        """The index of the sample nearest to ``point`` (2,)."""
        return int(np.argmin(np.linalg.norm(self.points - np.asarray(point, dtype=float), axis=1)))


def boundary_loop(shape, level: float, spacing: float, rays: int = 8192) -> BoundaryLoop:
    """Sample {sdf = level} of ``shape`` every ~``spacing`` of arc: bisection of the sdf along ``rays`` rays
    from the shape's centre (bounding-box centre), then resampling uniformly in arc length."""
    center = _center(shape)
    angles = np.linspace(-np.pi, np.pi, rays, endpoint=False)
    u = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    far = 2.0 * (level + np.max(np.abs(_corners(shape) - center)) + 1.0)
    if np.any(shape.signed_distance(center[None] + 0.0 * u[:1]) >= level):
        raise ValueError("boundary_loop: the obstacle's centre is not inside the offset curve")
    lo, hi = np.zeros(rays), np.full(rays, far)
    for _ in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        outside = shape.signed_distance(center + mid[:, None] * u) >= level
        lo, hi = np.where(outside, lo, mid), np.where(outside, mid, hi)
    ray_points = center + (0.5 * (lo + hi))[:, None] * u
    closed = np.vstack([ray_points, ray_points[:1]])
    ray_s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(closed, axis=0), axis=1))])
    length = float(ray_s[-1])
    n = max(16, int(np.ceil(length / spacing)))
    s = np.arange(n) * (length / n)
    points = np.stack([np.interp(s, ray_s, closed[:, 0]), np.interp(s, ray_s, closed[:, 1])], axis=1)
    normals = shape.normal(points)
    tangents = np.stack([-normals[:, 1], normals[:, 0]], axis=1)
    table_angles = np.concatenate([angles, [angles[0] + 2 * np.pi]])
    return BoundaryLoop(points, s, normals, tangents, length, float(level), center, table_angles, ray_s)


def _corners(shape) -> np.ndarray:
    from pfnav.fields.flowlines import _bbox_of

    xmin, xmax, ymin, ymax = _bbox_of(shape)
    return np.array([(xmin, ymin), (xmax, ymax)])


def _center(shape) -> np.ndarray:
    return _corners(shape).mean(axis=0)

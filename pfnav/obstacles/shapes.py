"""Obstacle shapes in the plane: batched signed distance (negative inside) and outward unit normal.

A shape spec is the YAML description; ``spec.build(batch)`` gives its *geometry*, the numerics with the
spec's batch fields as per-point arrays (a centre ``(B, 2)``, a radius ``(B,)``...; ``(2,)``/``()`` for a
single spec, which broadcast against any points). The geometry is written against an array namespace
(pfnav/arrays.py: numpy eagerly, jax.numpy under jit; no in-place updates). Its points are ``(B, 2)`` (one
per batch row) or, unbatched, any ``(..., 2)``. The spec's own ``signed_distance``/``normal`` are its
unbatched geometry's (figures, placement checks).
"""

from __future__ import annotations

from functools import cached_property
from typing import Literal

import numpy as np
from pydantic import PositiveFloat, model_validator

from pfnav.arrays import namespace
from pfnav.registry import ComponentSpec, register


def _norm(xp, v):
    return xp.sqrt(v[..., 0] ** 2 + v[..., 1] ** 2)


class Geometry:
    """Batched numerics of a shape: ``centre`` (its reference point, the harmonic_smc dipole's place) and the
    signed distance / outward normal of points."""

    centre: np.ndarray

    def signed_distance(self, points):
        raise NotImplementedError

    def normal(self, points):
        """The normalised gradient of the signed distance (central differences)."""
        xp = namespace(points)
        step = 1e-6
        ex, ey = xp.asarray([step, 0.0]), xp.asarray([0.0, step])
        grad = xp.stack([self.signed_distance(points + ex) - self.signed_distance(points - ex),
                         self.signed_distance(points + ey) - self.signed_distance(points - ey)], axis=-1)
        return grad / xp.maximum(_norm(xp, grad), 1e-300)[..., None]


class Disc(Geometry):
    def __init__(self, centre, radius):
        self.centre, self.radius = centre, radius

    def signed_distance(self, points):
        xp = namespace(points, self.centre)
        return _norm(xp, points - self.centre) - self.radius

    def normal(self, points):
        xp = namespace(points, self.centre)
        offset = points - self.centre
        return offset / xp.maximum(_norm(xp, offset), 1e-300)[..., None]


class Box(Geometry):
    """A rectangle of half sides ``half`` about ``centre``, turned by ``angle`` (rad, counter-clockwise)."""

    def __init__(self, centre, half, angle):
        self.centre, self.half, self.angle = centre, half, angle

    def _local(self, points):
        xp = namespace(points, self.centre, self.angle)
        rel = points - self.centre
        c, s = xp.cos(self.angle), xp.sin(self.angle)
        return xp, xp.stack([c * rel[..., 0] + s * rel[..., 1], -s * rel[..., 0] + c * rel[..., 1]], axis=-1)

    def signed_distance(self, points):
        xp, local = self._local(points)
        q = xp.abs(local) - self.half
        outside = _norm(xp, xp.maximum(q, 0.0))
        inside = xp.minimum(xp.maximum(q[..., 0], q[..., 1]), 0.0)
        return outside + inside


class Polygon(Geometry):
    def __init__(self, vertices):
        self.vertices = vertices
        self.centre = np.mean(vertices, axis=0)

    def signed_distance(self, points):
        xp = namespace(points)
        p = points[..., None, :]  # (..., 1, 2)
        a = xp.asarray(self.vertices)  # (E, 2)
        b = xp.roll(a, -1, axis=0)
        edge = b - a
        rel = p - a
        s = xp.clip(xp.sum(rel * edge, -1) / xp.sum(edge * edge, -1), 0.0, 1.0)
        distance = xp.min(_norm(xp, rel - s[..., None] * edge), axis=-1)
        # Even-odd rule: count edge crossings of a ray toward +x.
        ya, yb = a[:, 1], b[:, 1]
        py, px = p[..., 1], p[..., 0]
        straddles = (ya > py) != (yb > py)
        x_cross = a[:, 0] + (py - ya) * edge[:, 0] / xp.where(edge[:, 1] == 0, xp.inf, edge[:, 1])
        inside = xp.sum(straddles & (px < x_cross), axis=-1) % 2 == 1
        return xp.where(inside, -distance, distance)


class ShapeSpec(ComponentSpec):
    """Base of shape specs. ``signed_distance(points (B, 2)) -> (B,)``, ``normal(points) -> (B, 2)``."""

    def build(self, batch=None, world=None) -> Geometry:
        raise NotImplementedError

    @cached_property
    def geometry(self) -> Geometry:
        """The unbatched geometry (built once)."""
        return self.build()

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        return self.geometry.signed_distance(np.asarray(points, dtype=float))

    def normal(self, points: np.ndarray) -> np.ndarray:
        return self.geometry.normal(np.asarray(points, dtype=float))

    def contains(self, points: np.ndarray) -> np.ndarray:
        return self.signed_distance(points) < 0.0

    def _param(self, batch, name: str) -> np.ndarray:
        """``name`` over the batch, ``(B, ...)``, or the spec's own value without a batch axis."""
        return self.stacked(batch, name) if batch is not None else np.asarray(getattr(self, name), dtype=float)


@register("shape", "circle")
class CircleSpec(ShapeSpec):
    """Disc of a given centre and radius."""

    type: Literal["circle"] = "circle"
    center: tuple[float, float] = (0.0, 0.0)
    radius: PositiveFloat = 1.0

    batch_fields = ("center", "radius")

    def build(self, batch=None, world=None) -> Disc:
        return Disc(self._param(batch, "center"), self._param(batch, "radius"))


@register("shape", "rectangle")
class RectangleSpec(ShapeSpec):
    """Rectangle xmin <= x <= xmax, ymin <= y <= ymax, or ``center`` and ``size`` (its sides) instead;
    ``angle`` turns it about its centre (rad, counter-clockwise)."""

    type: Literal["rectangle"] = "rectangle"
    xmin: float | None = None  # default 0 (1 for xmax, ymax) unless `center` is given
    xmax: float | None = None
    ymin: float | None = None
    ymax: float | None = None
    center: tuple[float, float] | None = None
    size: tuple[PositiveFloat, PositiveFloat] | None = None
    angle: float = 0.0

    batch_fields = ("xmin", "xmax", "ymin", "ymax", "center", "size", "angle")

    @model_validator(mode="before")
    @classmethod
    def _edges(cls, data):
        if isinstance(data, dict) and data.get("center") is None:
            defaults = {"xmin": 0.0, "xmax": 1.0, "ymin": 0.0, "ymax": 1.0}
            data = {**data, **{k: v for k, v in defaults.items() if data.get(k) is None}}
        return data

    @model_validator(mode="after")
    def _not_empty(self):
        if (self.center is None) != (self.size is None):
            raise ValueError("a rectangle by `center` needs `size` (its two sides) too, and the other way round")
        if self.center is not None:
            if any(v is not None for v in (self.xmin, self.xmax, self.ymin, self.ymax)):
                raise ValueError("a rectangle: give `xmin`..`ymax` or `center` and `size`, not both")
            return self
        if not (self.xmax > self.xmin and self.ymax > self.ymin):
            raise ValueError(
                f"an empty or inverted rectangle: need xmin < xmax and ymin < ymax, got "
                f"x in [{self.xmin}, {self.xmax}], y in [{self.ymin}, {self.ymax}]"
            )
        return self

    @property
    def center_point(self) -> np.ndarray:
        if self.center is not None:
            return np.asarray(self.center, dtype=float)
        return np.array([(self.xmin + self.xmax) / 2, (self.ymin + self.ymax) / 2])

    @property
    def half_size(self) -> np.ndarray:
        if self.size is not None:
            return np.asarray(self.size, dtype=float) / 2
        return np.array([(self.xmax - self.xmin) / 2, (self.ymax - self.ymin) / 2])

    def build(self, batch=None, world=None) -> Box:
        angle = self._param(batch, "angle")
        if self.center is not None:
            return Box(self._param(batch, "center"), self._param(batch, "size") / 2, angle)
        x0, x1, y0, y1 = (self._param(batch, n) for n in ("xmin", "xmax", "ymin", "ymax"))
        centre = np.stack([(x0 + x1) / 2, (y0 + y1) / 2], axis=-1)
        half = np.stack([(x1 - x0) / 2, (y1 - y0) / 2], axis=-1)
        return Box(centre, half, angle)

    def corners(self) -> np.ndarray:
        """The four corners ``(4, 2)`` (counter-clockwise from the lower left, before the turn)."""
        half = self.half_size
        local = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * half
        c, s = np.cos(self.angle), np.sin(self.angle)
        return self.center_point + local @ np.array([[c, s], [-s, c]])


@register("shape", "polygon")
class PolygonSpec(ShapeSpec):
    """Simple polygon given by its vertices in order (either orientation)."""

    type: Literal["polygon"] = "polygon"
    vertices: list[tuple[float, float]] = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)]

    @model_validator(mode="after")
    def _enough_vertices(self):
        if len(self.vertices) < 3:
            raise ValueError(f"a polygon needs at least 3 vertices, got {len(self.vertices)}")
        return self

    def build(self, batch=None, world=None) -> Polygon:
        return Polygon(np.asarray(self.vertices, dtype=float))

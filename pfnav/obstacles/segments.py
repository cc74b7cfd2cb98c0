"""Thin obstacles in the plane: a segment and a wall (a polyline), each with a thickness.

Both are capsules around their centre line: the signed distance is the distance to the nearest point of
the line minus half the thickness, exact outside and inside (for a wall, the union of its segments'
capsules: exact outside; inside, the depth below the nearest segment's surface). A zero thickness is
refused: a point robot integrated with a finite step could jump across a line of no width unseen.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, PositiveFloat, model_validator

from pfnav.arrays import namespace
from pfnav.obstacles.shapes import Geometry, ShapeSpec
from pfnav.registry import register


def _to_polyline(points, a: np.ndarray, b: np.ndarray):
    """For points (..., 2) and segments a, b (E, 2): the distance to the nearest segment and the vector
    from its nearest point to the point, (...,) and (..., 2)."""
    xp = namespace(points)
    p = xp.asarray(points, dtype=float)[..., None, :]  # (..., 1, 2)
    edge = b - a  # (E, 2)
    length_sq = xp.maximum(xp.sum(edge * edge, axis=-1), 1e-300)
    s = xp.clip(xp.sum((p - a) * edge, axis=-1) / length_sq, 0.0, 1.0)  # (..., E)
    offset = p - (a + s[..., None] * edge)  # (..., E, 2)
    distance = xp.sqrt(xp.sum(offset * offset, axis=-1))
    nearest = xp.argmin(distance, axis=-1)
    picked = xp.take_along_axis(offset, nearest[..., None, None], axis=-2)[..., 0, :]
    return xp.min(distance, axis=-1), picked


class Capsules(Geometry):
    """The geometry: capsules of ``thickness`` around the segments a -> b (E, 2) (not batched)."""

    def __init__(self, a: np.ndarray, b: np.ndarray, thickness: float):
        self.a, self.b, self.thickness = a, b, thickness
        self.centre = np.mean(np.vstack([a, b[-1:]]), axis=0)  # the centre line's mean point
        self.fallback = np.array([-(b - a)[0, 1], (b - a)[0, 0]]) / np.linalg.norm(b[0] - a[0])

    def signed_distance(self, points):
        distance, _ = _to_polyline(points, self.a, self.b)
        return distance - self.thickness / 2

    def normal(self, points):
        """The unit vector from the nearest centre-line point (any unit vector on the line itself)."""
        xp = namespace(points)
        distance, offset = _to_polyline(points, self.a, self.b)
        on_line = distance[..., None] <= 1e-300
        return xp.where(on_line, self.fallback, offset / xp.maximum(distance[..., None], 1e-300))


class _Capsules(ShapeSpec):
    """Shared by segment and wall: capsules of ``thickness`` around segments a -> b."""

    thickness: PositiveFloat = Field(0.05, description="full width of the obstacle [m]")

    def _segments(self) -> tuple[np.ndarray, np.ndarray]:  # pragma: no cover - abstract
        raise NotImplementedError

    def build(self, batch=None, world=None) -> Capsules:
        return Capsules(*self._segments(), self.thickness)

    @property
    def center(self) -> np.ndarray:
        """The mean of the centre line's points (a reference point, e.g. for figures)."""
        return self.geometry.centre


@register("shape", "segment")
class SegmentSpec(_Capsules):
    """A straight segment from ``a`` to ``b`` of width ``thickness`` (a capsule: rounded ends)."""

    type: Literal["segment"] = "segment"
    a: tuple[float, float] = (0.0, 0.0)
    b: tuple[float, float] = (1.0, 0.0)

    @model_validator(mode="after")
    def _has_length(self):
        if self.a == self.b:
            raise ValueError(f"a segment needs two different end points, got a = b = {list(self.a)} (use a circle)")
        return self

    def _segments(self):
        return np.array([self.a], dtype=float), np.array([self.b], dtype=float)


@register("shape", "wall")
class WallSpec(_Capsules):
    """A wall along the polyline ``points`` (>= 2 points, consecutive ones distinct) of width ``thickness``."""

    type: Literal["wall"] = "wall"
    points: list[tuple[float, float]] = Field([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0)], min_length=2)

    @model_validator(mode="after")
    def _distinct(self):
        for k, (p, q) in enumerate(zip(self.points[:-1], self.points[1:], strict=True)):
            if p == q:
                raise ValueError(f"a wall's points {k} and {k + 1} are equal ({list(p)}): each piece needs a length")
        return self

    def _segments(self):
        points = np.asarray(self.points, dtype=float)
        return points[:-1], points[1:]

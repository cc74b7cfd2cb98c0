"""Obstacle shapes in the plane: batched signed distance (negative inside) and outward unit normal."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import PositiveFloat, model_validator

from pfnav.arrays import namespace
from pfnav.registry import ComponentSpec, register


class ShapeSpec(ComponentSpec):
    """Base of shape specs. ``signed_distance(points (B, 2)) -> (B,)``, ``normal(points) -> (B, 2)``."""

    def build(self, batch=None, world=None):
        return self

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def normal(self, points: np.ndarray) -> np.ndarray:
        """Outward unit normal: the normalised gradient of the signed distance (central differences)."""
        step = 1e-6
        grad = np.stack(
            [
                self.signed_distance(points + [step, 0.0]) - self.signed_distance(points - [step, 0.0]),
                self.signed_distance(points + [0.0, step]) - self.signed_distance(points - [0.0, step]),
            ],
            axis=-1,
        )
        return grad / np.maximum(np.linalg.norm(grad, axis=-1, keepdims=True), 1e-300)

    def contains(self, points: np.ndarray) -> np.ndarray:
        return self.signed_distance(points) < 0.0


@register("shape", "circle")
class CircleSpec(ShapeSpec):
    """Disc of a given centre and radius."""

    type: Literal["circle"] = "circle"
    center: tuple[float, float] = (0.0, 0.0)
    radius: PositiveFloat = 1.0

    def signed_distance(self, points):
        xp = namespace(points)
        return xp.linalg.norm(xp.asarray(points) - xp.asarray(self.center), axis=-1) - self.radius

    def normal(self, points):
        xp = namespace(points)
        offset = xp.asarray(points) - xp.asarray(self.center)
        return offset / xp.maximum(xp.linalg.norm(offset, axis=-1, keepdims=True), 1e-300)


@register("shape", "rectangle")
class RectangleSpec(ShapeSpec):
    """Axis-aligned rectangle xmin <= x <= xmax, ymin <= y <= ymax."""

    type: Literal["rectangle"] = "rectangle"
    xmin: float = 0.0
    xmax: float = 1.0
    ymin: float = 0.0
    ymax: float = 1.0

    @model_validator(mode="after")
    def _not_empty(self):
        if not (self.xmax > self.xmin and self.ymax > self.ymin):
            raise ValueError(
                f"an empty or inverted rectangle: need xmin < xmax and ymin < ymax, got "
                f"x in [{self.xmin}, {self.xmax}], y in [{self.ymin}, {self.ymax}]"
            )
        return self

    @property
    def center(self) -> np.ndarray:
        return np.array([(self.xmin + self.xmax) / 2, (self.ymin + self.ymax) / 2])

    @property
    def half_size(self) -> np.ndarray:
        return np.array([(self.xmax - self.xmin) / 2, (self.ymax - self.ymin) / 2])

    def signed_distance(self, points):
        q = np.abs(np.asarray(points) - self.center) - self.half_size
        outside = np.linalg.norm(np.maximum(q, 0.0), axis=-1)
        inside = np.minimum(np.max(q, axis=-1), 0.0)
        return outside + inside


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

    def signed_distance(self, points):
        p = np.asarray(points, dtype=float)[..., None, :]  # (B, 1, 2)
        a = np.asarray(self.vertices, dtype=float)  # (E, 2)
        b = np.roll(a, -1, axis=0)
        edge = b - a
        rel = p - a
        s = np.clip(np.sum(rel * edge, -1) / np.sum(edge * edge, -1), 0.0, 1.0)
        distance = np.min(np.linalg.norm(rel - s[..., None] * edge, axis=-1), axis=-1)
        # Even-odd rule: count edge crossings of a ray toward +x.
        ya, yb = a[:, 1], b[:, 1]
        py, px = p[..., 1], p[..., 0]
        straddles = (ya > py) != (yb > py)
        x_cross = a[:, 0] + (py - ya) * edge[:, 0] / np.where(edge[:, 1] == 0, np.inf, edge[:, 1])
        inside = np.sum(straddles & (px < x_cross), axis=-1) % 2 == 1
        return np.where(inside, -distance, distance)

"""A robot footprint as obstacle growth: the robot a disc of radius r, its centre a point.

The robot's disc overlaps an obstacle exactly where its centre lies within r of it (the Minkowski sum of the
obstacle and the disc), so ``grown`` (signed distance = the inner shape's minus r) makes the simulator's
point-robot distances the footprint's: ``collided`` is body contact, ``min_clearance`` the gap between the
robot's disc and the obstacle. Exact for shapes with an exact signed distance outside (circle, rectangle,
polygon). The figures draw the inner shape (the obstacle itself) and the grown outline.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, field_validator

from pfnav.obstacles.shapes import Geometry, ShapeSpec
from pfnav.registry import lookup, register


@register("shape", "grown")
class GrownSpec(ShapeSpec):
    """An obstacle ``shape`` grown by the robot's footprint radius ``by`` (the region the centre must avoid)."""

    type: Literal["grown"] = "grown"
    shape: Any = Field(description="the obstacle itself: any shape spec (circle, rectangle, polygon)")
    by: NonNegativeFloat = Field(description="the robot's footprint radius [m]")

    @classmethod
    def example(cls):
        return cls(shape={"type": "circle", "center": [0.0, 0.0], "radius": 0.5}, by=0.5)

    @field_validator("shape", mode="before")
    @classmethod
    def _inner(cls, value):
        if isinstance(value, ShapeSpec):
            return value
        if not isinstance(value, dict) or "type" not in value:
            raise ValueError("`shape` must be a shape spec with a `type` (circle, rectangle, polygon)")
        if value["type"] == "grown":
            raise ValueError("a grown shape inside a grown shape: grow the inner shape once by the sum")
        return lookup("shape", value["type"]).model_validate(value)

    batch_fields = ("by",)  # and the inner shape's, as ``shape.<field>``

    @property
    def center(self) -> np.ndarray:
        """The inner shape's reference point (where the harmonic_smc dipole sits)."""
        return self.shape.build().centre

    def build(self, batch=None, world=None) -> Grown:
        inner = None if batch is None else _Inner(batch)
        return Grown(self.shape.build(inner), self._param(batch, "by"))


class _Inner:
    """The inner shape's view of a grown shape's batch: its fields are the outer ``shape.<field>``."""

    def __init__(self, batch):
        self.batch = batch

    def __len__(self) -> int:
        return len(self.batch)

    def stacked_values(self, name: str) -> np.ndarray:
        if hasattr(self.batch, "stacked_values"):
            return self.batch.stacked_values(f"shape.{name}")
        return np.asarray([_dotted(spec.shape, name) for spec in self.batch], dtype=float)


def _dotted(obj, path: str):
    for part in path.split("."):
        obj = getattr(obj, part)
    return obj


class Grown(Geometry):
    """The inner geometry's signed distance minus ``by`` (the Minkowski sum with the robot's disc)."""

    def __init__(self, inner: Geometry, by):
        self.inner, self.by = inner, by
        self.centre = inner.centre

    def signed_distance(self, points):
        return self.inner.signed_distance(points) - self.by

    def normal(self, points):
        return self.inner.normal(points)

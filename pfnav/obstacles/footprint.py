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

from pfnav.obstacles.shapes import ShapeSpec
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

    @property
    def center(self) -> np.ndarray:
        """The inner shape's reference point (where the harmonic_smc dipole sits)."""
        from pfnav.control.harmonic_smc import shape_centre

        return shape_centre(self.shape)

    def signed_distance(self, points):
        return self.shape.signed_distance(points) - self.by

    def normal(self, points):
        return self.shape.normal(points)

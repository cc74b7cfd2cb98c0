"""Obstacle motion laws: a displacement that is a pure function of time, ``offset(t) -> (2,)``."""

from __future__ import annotations

from typing import Literal

import numpy as np

from pfnav.registry import ComponentSpec, register


class MotionSpec(ComponentSpec):
    def build(self, batch=None, world=None):
        return self

    def offset(self, t: float) -> np.ndarray:
        raise NotImplementedError

    def velocity(self, t: float, step: float = 1e-6) -> np.ndarray:
        return (self.offset(t + step) - self.offset(t - step)) / (2 * step)


@register("motion", "static")
class StaticSpec(MotionSpec):
    """The obstacle does not move."""

    type: Literal["static"] = "static"

    def offset(self, t):
        return np.zeros(2)


@register("motion", "linear")
class LinearSpec(MotionSpec):
    """Constant velocity: offset(t) = velocity * t."""

    type: Literal["linear"] = "linear"
    velocity_xy: tuple[float, float] = (0.0, 0.0)

    def offset(self, t):
        return np.asarray(self.velocity_xy) * t


@register("motion", "circular")
class CircularSpec(MotionSpec):
    """Rigid translation along a circle about ``pivot``: the shape's reference point orbits it."""

    type: Literal["circular"] = "circular"
    pivot: tuple[float, float] = (0.0, 0.0)
    angular_speed: float = 0.0
    reference: tuple[float, float] = (1.0, 0.0)  # the shape's reference point at t = 0

    def offset(self, t):
        start = np.asarray(self.reference) - self.pivot
        angle = self.angular_speed * t
        c, s = np.cos(angle), np.sin(angle)
        return np.array([c * start[0] - s * start[1], s * start[0] + c * start[1]]) - start

"""Obstacle motion laws: a displacement that is a pure function of time, ``offset(t) -> (2,)``, and its
rate ``velocity(t) -> (2,)`` (analytic where the law gives it; a central difference otherwise)."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import PositiveFloat, model_validator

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

    def velocity(self, t, step: float = 1e-6):
        return np.zeros(2)


@register("motion", "linear")
class LinearSpec(MotionSpec):
    """Constant velocity: offset(t) = velocity * t, given as ``velocity_xy`` or as ``speed`` and ``heading``
    (radians from +x; a sweep can then draw the direction alone)."""

    type: Literal["linear"] = "linear"
    velocity_xy: tuple[float, float] | None = None
    speed: float | None = None
    heading: float | None = None

    @model_validator(mode="after")
    def _one_velocity(self):
        polar = (self.speed is not None, self.heading is not None)
        if any(polar) and not all(polar):
            raise ValueError("linear motion: give `speed` and `heading` together")
        if all(polar) and self.velocity_xy is not None:
            raise ValueError("linear motion: give `velocity_xy` or `speed` and `heading`, not both")
        return self

    @property
    def velocity_vector(self) -> np.ndarray:
        if self.speed is not None:
            return self.speed * np.array([np.cos(self.heading), np.sin(self.heading)])
        return np.asarray(self.velocity_xy or (0.0, 0.0), dtype=float)

    def offset(self, t):
        return self.velocity_vector * t

    def velocity(self, t, step: float = 1e-6):
        return self.velocity_vector


@register("motion", "circular")
class CircularSpec(MotionSpec):
    """Rigid translation along a circle about ``pivot``: the shape's reference point (placed at ``reference``)
    orbits it at ``angular_speed`` (rad/s, counter-clockwise > 0), starting ``phase`` rad further round."""

    type: Literal["circular"] = "circular"
    pivot: tuple[float, float] = (0.0, 0.0)
    angular_speed: float = 0.0
    reference: tuple[float, float] = (1.0, 0.0)  # where the shape's reference point is placed
    phase: float = 0.0  # the orbit angle at t = 0, from ``reference`` [rad]

    def offset(self, t):
        start = np.asarray(self.reference) - self.pivot
        angle = self.angular_speed * t + self.phase
        c, s = np.cos(angle), np.sin(angle)
        return np.array([c * start[0] - s * start[1], s * start[0] + c * start[1]]) - start

    def velocity(self, t, step: float = 1e-6):
        start = np.asarray(self.reference) - self.pivot
        angle = self.angular_speed * t + self.phase
        c, s = np.cos(angle), np.sin(angle)
        return self.angular_speed * np.array([-s * start[0] - c * start[1], c * start[0] - s * start[1]])


@register("motion", "waypoints")
class WaypointsSpec(MotionSpec):
    """Piecewise-linear path through ``waypoints`` at constant ``speed``: the shape's reference point (placed
    at the first waypoint at t = 0) moves waypoint to waypoint; at the last it stops, or with ``loop`` goes
    back to the first and round again. Positions come from ``np.interp`` on the cumulative arc length."""

    type: Literal["waypoints"] = "waypoints"
    waypoints: list[tuple[float, float]]
    speed: PositiveFloat
    loop: bool = False

    @classmethod
    def example(cls):
        return cls(waypoints=[(0.0, 0.0), (3.0, 0.0), (3.0, 4.0)], speed=1.0, loop=True)

    @model_validator(mode="after")
    def _path(self):
        if len(self.waypoints) < 2:
            raise ValueError(f"waypoints: need at least 2 points, got {len(self.waypoints)}")
        if np.any(np.linalg.norm(np.diff(self._points(), axis=0), axis=1) == 0):
            raise ValueError("waypoints: two consecutive waypoints coincide (a zero-length segment)")
        return self

    def _points(self) -> np.ndarray:
        points = np.asarray(self.waypoints, dtype=float)
        return np.vstack([points, points[:1]]) if self.loop else points

    def _arc(self) -> tuple[np.ndarray, np.ndarray]:
        points = self._points()
        return points, np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])

    def _distance(self, t: float, arc: np.ndarray) -> float:
        travelled = self.speed * max(float(t), 0.0)
        return travelled % arc[-1] if self.loop else min(travelled, arc[-1])

    def offset(self, t):
        points, arc = self._arc()
        s = self._distance(t, arc)
        return np.array([np.interp(s, arc, points[:, 0]), np.interp(s, arc, points[:, 1])]) - points[0]

    def velocity(self, t, step: float = 1e-6):
        points, arc = self._arc()
        s = self._distance(t, arc)
        if t < 0 or (not self.loop and s >= arc[-1]):
            return np.zeros(2)
        segment = min(int(np.searchsorted(arc, s, side="right")) - 1, len(points) - 2)
        direction = points[segment + 1] - points[segment]
        return self.speed * direction / np.linalg.norm(direction)

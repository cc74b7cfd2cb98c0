"""Obstacle motion laws: a displacement that is a pure function of time, ``offset(t)``, and its rate
``velocity(t)`` (analytic).

A motion spec is the YAML description; ``spec.build(batch)`` gives its *path*, the numerics with the spec's
batch fields as per-point arrays (``(B,)``, ``(B, 2)``): ``offset(t)`` and ``velocity(t)`` are then
``(B, 2)``, one row per batch point (``(2,)`` for a single spec). Paths are written against an array
namespace (pfnav/arrays.py): no in-place updates, no Python ``if`` on array values. The spec's own
``offset``/``velocity`` are its unbatched path's.
"""

from __future__ import annotations

from functools import cached_property
from typing import Literal

import numpy as np
from pydantic import PositiveFloat, model_validator

from pfnav.arrays import namespace
from pfnav.registry import ComponentSpec, register


class MotionSpec(ComponentSpec):
    def build(self, batch=None, world=None):
        raise NotImplementedError

    def _param(self, batch, name: str) -> np.ndarray:
        return self.stacked(batch, name) if batch is not None else np.asarray(getattr(self, name), dtype=float)

    @cached_property
    def path(self):
        """The unbatched path (built once)."""
        return self.build()

    def offset(self, t: float) -> np.ndarray:
        return self.path.offset(t)

    def velocity(self, t: float) -> np.ndarray:
        return self.path.velocity(t)


class Still:
    def __init__(self, size: int | None):
        self.shape = (2,) if size is None else (size, 2)

    def offset(self, t):
        return np.zeros(self.shape)

    def velocity(self, t):
        return np.zeros(self.shape)


@register("motion", "static")
class StaticSpec(MotionSpec):
    """The obstacle does not move."""

    type: Literal["static"] = "static"

    def build(self, batch=None, world=None) -> Still:
        return Still(None if batch is None else len(batch))


class Straight:
    """offset(t) = velocity (t - epoch)."""

    def __init__(self, velocity, epoch):
        self.v, self.epoch = velocity, epoch

    def offset(self, t):
        return self.v * (t - self.epoch)[..., None]

    def velocity(self, t):
        return self.v + 0.0 * self.epoch[..., None]


@register("motion", "linear")
class LinearSpec(MotionSpec):
    """Constant velocity, given as ``velocity_xy`` or as ``speed`` and ``heading`` (radians from +x; a sweep
    can then draw the direction alone). The shape is where its spec places it at t = ``epoch`` (default 0):
    offset(t) = velocity (t - epoch), so a sweep can draw where and when an obstacle crosses a point."""

    type: Literal["linear"] = "linear"
    velocity_xy: tuple[float, float] | None = None
    speed: float | None = None
    heading: float | None = None
    epoch: float = 0.0

    batch_fields = ("velocity_xy", "speed", "heading", "epoch")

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
        return self.build().velocity(0.0)

    def build(self, batch=None, world=None) -> Straight:
        epoch = self._param(batch, "epoch")
        if self.speed is not None:
            speed, heading = self._param(batch, "speed"), self._param(batch, "heading")
            velocity = speed[..., None] * np.stack([np.cos(heading), np.sin(heading)], axis=-1)
        elif self.velocity_xy is not None:
            velocity = self._param(batch, "velocity_xy")
        else:
            velocity = np.zeros(epoch.shape + (2,))
        return Straight(velocity, epoch)


class Orbit:
    """The reference point ``pivot + start`` turned about ``pivot`` by angular_speed (t - epoch) + phase."""

    def __init__(self, start, angular_speed, phase, epoch):
        self.start, self.w, self.phase, self.epoch = start, angular_speed, phase, epoch

    def _turn(self, t):
        xp = namespace(self.start, self.w)
        angle = self.w * (t - self.epoch) + self.phase
        return xp, xp.cos(angle), xp.sin(angle)

    def offset(self, t):
        xp, c, s = self._turn(t)
        x, y = self.start[..., 0], self.start[..., 1]
        return xp.stack([c * x - s * y - x, s * x + c * y - y], axis=-1)

    def velocity(self, t):
        xp, c, s = self._turn(t)
        x, y = self.start[..., 0], self.start[..., 1]
        return self.w[..., None] * xp.stack([-s * x - c * y, c * x - s * y], axis=-1)


@register("motion", "circular")
class CircularSpec(MotionSpec):
    """Rigid translation along a circle about ``pivot``: the shape's reference point (placed at ``reference``)
    orbits it at ``angular_speed`` (rad/s, counter-clockwise > 0); at t = ``epoch`` (default 0) it is
    ``phase`` rad further round than ``reference``."""

    type: Literal["circular"] = "circular"
    pivot: tuple[float, float] = (0.0, 0.0)
    angular_speed: float = 0.0
    reference: tuple[float, float] = (1.0, 0.0)  # where the shape's reference point is placed
    phase: float = 0.0  # the orbit angle at t = epoch, from ``reference`` [rad]
    epoch: float = 0.0

    batch_fields = ("pivot", "angular_speed", "reference", "phase", "epoch")

    def build(self, batch=None, world=None) -> Orbit:
        start = self._param(batch, "reference") - self._param(batch, "pivot")
        return Orbit(start, *(self._param(batch, n) for n in ("angular_speed", "phase", "epoch")))


class Polyline:
    """Constant ``speed`` (per point, ``(B,)``) along one shared polyline (``points (P, 2)``, ``arc (P,)``)."""

    def __init__(self, points, arc, speed, loop: bool):
        self.points, self.arc, self.speed, self.loop = points, arc, speed, loop

    def _distance(self, t):
        xp = namespace(self.speed, t)
        travelled = self.speed * xp.maximum(t, 0.0)
        return xp, xp.mod(travelled, self.arc[-1]) if self.loop else xp.minimum(travelled, self.arc[-1])

    def offset(self, t):
        xp, s = self._distance(t)
        position = xp.stack([xp.interp(s, self.arc, self.points[:, 0]), xp.interp(s, self.arc, self.points[:, 1])],
                            axis=-1)
        return position - self.points[0]

    def velocity(self, t):
        xp, s = self._distance(t)
        segment = xp.clip(xp.searchsorted(self.arc, s, side="right") - 1, 0, len(self.points) - 2)
        direction = self.points[segment + 1] - self.points[segment]
        unit = direction / xp.sqrt(xp.sum(direction**2, axis=-1, keepdims=True))
        moving = (t >= 0) & (self.loop | (s < self.arc[-1]))
        return xp.where(moving, self.speed, 0.0)[..., None] * unit


@register("motion", "waypoints")
class WaypointsSpec(MotionSpec):
    """Piecewise-linear path through ``waypoints`` at constant ``speed``: the shape's reference point (placed
    at the first waypoint at t = 0) moves waypoint to waypoint; at the last it stops, or with ``loop`` goes
    back to the first and round again. Positions interpolate the cumulative arc length."""

    type: Literal["waypoints"] = "waypoints"
    waypoints: list[tuple[float, float]]
    speed: PositiveFloat
    loop: bool = False

    batch_fields = ("speed",)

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

    def build(self, batch=None, world=None) -> Polyline:
        points = self._points()
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
        return Polyline(points, arc, self._param(batch, "speed"), self.loop)

"""Planar unit point mass with viscous damping, x'' = u / m - kd x' (attractor_dynamics eqs 9-10)."""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.plants.base import Plant, PlantSpec
from pfnav.registry import register


@register("plant", "point_mass_2d")
class PointMass2DSpec(PlantSpec):
    """Point mass in the plane with damping kd (attractor_dynamics eqs 9-10)."""

    type: Literal["point_mass_2d"] = "point_mass_2d"
    mass: PositiveFloat = 1.0
    damping: NonNegativeFloat = 1.0

    state_names = ("x", "y", "vx", "vy")
    batch_fields = ("mass", "damping")
    ablations: ClassVar[dict[str, str]] = {
        "no_damping": "eq 9 without the dissipative -kd x' (Khatib's eq 3 term)",
        "unit_mass": "eq 9's unit mass assumed whatever `mass` says: x'' = u - kd x' instead of u/m - kd x'",
    }

    def build(self, batch=None, world=None) -> PointMass2D:
        mass = self.stacked(batch, "mass")
        mass = np.ones_like(mass) if self.ablated("unit_mass") else mass
        damping = self.stacked(batch, "damping") * (0.0 if self.ablated("no_damping") else 1.0)
        return PointMass2D(mass, damping)


class PointMass2D(Plant):
    state_names = ("x", "y", "vx", "vy")
    control_names = ("fx", "fy")
    task_names = ("x", "y")

    def __init__(self, mass: np.ndarray, damping: np.ndarray):
        self.mass = np.asarray(mass, dtype=float)[:, None]
        self.damping = np.asarray(damping, dtype=float)[:, None]

    def derivative(self, t, state, control):
        velocity = state[:, 2:4]
        return namespace(state, control).concatenate([velocity, control / self.mass - self.damping * velocity], axis=1)

    def task_position(self, state):
        return state[:, 0:2]

    def task_velocity(self, state):
        return state[:, 2:4]

    def jacobian(self, state):
        xp = namespace(state)
        return xp.broadcast_to(xp.eye(2), (state.shape[0], 2, 2)) + 0.0

    def configuration_from_task(self, position):
        return position

"""1-D unit mass ``m x'' = u`` (vector_potential, eq 15)."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import PositiveFloat

from pfnav.arrays import namespace
from pfnav.plants.base import Plant, PlantSpec
from pfnav.registry import register


@register("plant", "point_mass_1d")
class PointMass1DSpec(PlantSpec):
    """Point mass on a line, m x'' = u (vector_potential eq 15)."""

    type: Literal["point_mass_1d"] = "point_mass_1d"
    mass: PositiveFloat = 1.0

    state_names = ("x", "v")
    batch_fields = ("mass",)
    ablations = {
        "printed_half": "eq 15 with the printed stray 1/2 on the control: m x'' = u / 2 (x'' + 2 xi w x' + "
                        "w^2 x = 1/2 u as printed, applied to the whole control)",
    }

    def build(self, batch=None, world=None) -> PointMass1D:
        mass = self.stacked(batch, "mass")
        return PointMass1D(mass=2.0 * mass if self.ablated("printed_half") else mass)


class PointMass1D(Plant):
    state_names = ("x", "v")
    control_names = ("u",)
    task_names = ("x",)

    def __init__(self, mass: np.ndarray):
        self.mass = np.asarray(mass, dtype=float)  # (B,)

    def derivative(self, t, state, control):
        xp = namespace(state, control)
        return xp.stack([state[:, 1], control[:, 0] / self.mass], axis=1)

    def task_position(self, state):
        return state[:, :1]

    def task_velocity(self, state):
        return state[:, 1:2]

    def jacobian(self, state):
        return namespace(state).ones((state.shape[0], 1, 1))

    def to_generalized(self, state, task_force):
        """J = 1: the task force is the generalized force (J^T f computed exactly, without the einsum)."""
        return task_force

    def configuration_from_task(self, position):
        return position

"""Khatib's classical potential field (attractor_dynamics eqs 4-7), as two task-space terms that add up.

Attractive, eq 6-7:  U_att = xi |x - x_goal|^2 / 2,            F_att = -xi (x - x_goal)
Repulsive, eq 4-5:   U_rep = eta (1/d - 1/d0)^2 / 2 for d <= d0, F_rep = eta (1/d - 1/d0) / d^2 * n
with d the signed distance to each obstacle and n its outward normal; every obstacle shape works.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.control.base import Term, TermSpec, World
from pfnav.registry import register


def attractive_force(position: np.ndarray, goal: np.ndarray, xi) -> np.ndarray:
    """Eq 7: F_a = -xi (x - x_goal); position, goal (B, 2), xi (B, 1) or scalar."""
    return -xi * (position - goal)


def repulsive_force(position: np.ndarray, obstacles, t: float, eta, d0, min_distance: float = 1e-6,
                    robot_radius: float = 0.0) -> np.ndarray:
    """Eq 6 summed over obstacles: eta (1/d - 1/d0)/d^2 n for d <= d0; eta, d0 (B,) or scalars.

    d is measured from a disc robot's rim (``robot_radius``; 0 = a point robot).
    """
    xp = namespace(position, eta, d0)
    force = xp.zeros_like(position)
    for obstacle in obstacles:
        d = xp.maximum(obstacle.signed_distance(position, t) - robot_radius, min_distance)
        magnitude = xp.where(d <= d0, eta * (1 / d - 1 / d0) / d**2, 0.0)
        force = force + magnitude[:, None] * obstacle.normal(position, t)
    return force


@register("term", "khatib_attractive")
class KhatibAttractiveSpec(TermSpec):
    """Khatib attractive force -xi (x - x_goal) (attractor_dynamics eqs 6-7)."""

    type: Literal["khatib_attractive"] = "khatib_attractive"
    xi: NonNegativeFloat = 1.0

    batch_fields = ("xi",)

    @classmethod
    def example_plant(cls):
        from pfnav.plants.point_mass_2d import PointMass2DSpec

        return PointMass2DSpec()

    def build(self, batch=None, world: World | None = None) -> KhatibAttractive:
        return KhatibAttractive(self.label, self.stacked(batch, "xi"), world)


class KhatibAttractive(Term):
    def __init__(self, name, xi, world: World):
        self.name, self.xi, self.plant, self.goal = name, xi[:, None], world.plant, world.goal

    def __call__(self, t, state):
        force = attractive_force(self.plant.task_position(state), self.goal, self.xi)
        return self.plant.to_generalized(state, force)


@register("term", "khatib_repulsive")
class KhatibRepulsiveSpec(TermSpec):
    """Khatib repulsive force eta (1/d - 1/d0)/d^2 n within d0 of each obstacle (attractor_dynamics eqs 4-5)."""

    type: Literal["khatib_repulsive"] = "khatib_repulsive"
    eta: NonNegativeFloat = 1.0
    d0: PositiveFloat = 1.0
    min_distance: PositiveFloat = 1e-6  # guards 1/d at contact; a collision shows in the metrics

    batch_fields = ("eta", "d0")

    @classmethod
    def example_plant(cls):
        from pfnav.plants.point_mass_2d import PointMass2DSpec

        return PointMass2DSpec()

    def build(self, batch=None, world: World | None = None) -> KhatibRepulsive:
        return KhatibRepulsive(self, self.stacked(batch, "eta"), self.stacked(batch, "d0"), world)


class KhatibRepulsive(Term):
    def __init__(self, spec, eta, d0, world: World):
        self.name, self.eta, self.d0, self.min_distance = spec.label, eta, d0, spec.min_distance
        self.plant, self.obstacles = world.plant, world.obstacles

    def __call__(self, t, state):
        position = self.plant.task_position(state)
        force = repulsive_force(position, self.obstacles, t, self.eta, self.d0, self.min_distance)
        return self.plant.to_generalized(state, force)

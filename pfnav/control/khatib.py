"""Khatib's classical potential field (attractor_dynamics eqs 4-7), as two task-space terms that add up.

Attractive, eq 6-7:  U_att = xi |x - x_goal|^2 / 2,            F_att = -xi (x - x_goal)
Repulsive, eq 4-5:   U_rep = eta (1/d - 1/d0)^2 / 2 for d <= d0, F_rep = eta (1/d - 1/d0) / d^2 * n
with d the signed distance to each obstacle and n its outward normal; every obstacle shape works.
"""

from __future__ import annotations

from typing import ClassVar, Literal

import numpy as np
from pydantic import NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.control.base import Term, TermSpec, World
from pfnav.registry import register


def attractive_force(position: np.ndarray, goal: np.ndarray, xi) -> np.ndarray:
    """Eq 7: F_a = -xi (x - x_goal); position, goal (B, 2), xi (B, 1) or scalar."""
    return -xi * (position - goal)


def repulsive_force(position: np.ndarray, obstacles, t: float, eta, d0, min_distance: float = 1e-6,
                    robot_radius: float = 0.0, inverse_square: bool = True, d0_offset: bool = True) -> np.ndarray:
    """Eq 6 summed over obstacles: eta (1/d - 1/d0)/d^2 n for d <= d0; eta, d0 (B,) or scalars.

    d is measured from a disc robot's rim (``robot_radius``; 0 = a point robot). ``inverse_square`` /
    ``d0_offset`` False drop eq 6's 1/d^2 or its -1/d0 (ablations).
    """
    xp = namespace(position, eta, d0)
    force = xp.zeros_like(position)
    for obstacle in obstacles:
        d = xp.maximum(obstacle.signed_distance(position, t) - robot_radius, min_distance)
        factor = (1 / d - 1 / d0) if d0_offset else 1 / d
        magnitude = xp.where(d <= d0, eta * factor / (d**2 if inverse_square else 1.0), 0.0)
        force = force + magnitude[:, None] * obstacle.normal(position, t)
    return force


@register("term", "khatib_attractive")
class KhatibAttractiveSpec(TermSpec):
    """Khatib attractive force -xi (x - x_goal) (attractor_dynamics eqs 6-7)."""

    type: Literal["khatib_attractive"] = "khatib_attractive"
    xi: NonNegativeFloat = 1.0

    batch_fields = ("xi",)
    ablations: ClassVar[dict[str, str]] = {
        "sign": "eq 7 with its sign flipped: F_a = +xi (x - x_t) pushes away from the target",
        "conic": "eq 7 with the unit vector: F_a = -xi (x - x_t)/|x - x_t| (a conic well, not eq 5's quadratic)",
    }

    @classmethod
    def example_plant(cls):
        from pfnav.plants.point_mass_2d import PointMass2DSpec

        return PointMass2DSpec()

    def build(self, batch=None, world: World | None = None) -> KhatibAttractive:
        return KhatibAttractive(self, self.stacked(batch, "xi"), world)


class KhatibAttractive(Term):
    def __init__(self, spec: KhatibAttractiveSpec, xi, world: World):
        self.name, self.xi, self.plant, self.goal = spec.label, xi[:, None], world.plant, world.goal
        self.sign = -1.0 if spec.ablated("sign") else 1.0
        self.conic = spec.ablated("conic")

    def __call__(self, t, state):
        position = self.plant.task_position(state)
        force = self.sign * attractive_force(position, self.goal, self.xi)
        if self.conic:
            xp = namespace(position)
            force = force / xp.maximum(xp.linalg.norm(position - self.goal, axis=1, keepdims=True), 1e-12)
        return self.plant.to_generalized(state, force)


@register("term", "khatib_repulsive")
class KhatibRepulsiveSpec(TermSpec):
    """Khatib repulsive force eta (1/d - 1/d0)/d^2 n within d0 of each obstacle (attractor_dynamics eqs 4-5)."""

    type: Literal["khatib_repulsive"] = "khatib_repulsive"
    eta: NonNegativeFloat = 1.0
    d0: PositiveFloat = 1.0
    min_distance: PositiveFloat = 1e-6  # guards 1/d at contact; a collision shows in the metrics

    batch_fields = ("eta", "d0")
    ablations: ClassVar[dict[str, str]] = {
        "sign": "eq 6 with its sign flipped: the obstacles attract",
        "no_inverse_square": "eq 6 without its 1/d^2: eta (1/d - 1/d0) n",
        "no_d0_offset": "eq 6 without its -1/d0: eta / d^3 n, which jumps at d0",
    }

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
        self.sign = -1.0 if spec.ablated("sign") else 1.0
        self.inverse_square, self.d0_offset = not spec.ablated("no_inverse_square"), not spec.ablated("no_d0_offset")

    def __call__(self, t, state):
        position = self.plant.task_position(state)
        force = self.sign * repulsive_force(position, self.obstacles, t, self.eta, self.d0, self.min_distance,
                                            inverse_square=self.inverse_square, d0_offset=self.d0_offset)
        return self.plant.to_generalized(state, force)

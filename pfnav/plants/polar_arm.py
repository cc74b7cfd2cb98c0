"""Polar manipulator with only its gripper in the workspace (vector_potential eq 20).

    [M r^2  0] [theta'']   [ 2 M r r' theta' ]   [tau]
    [0      M] [r''    ] + [ -M r theta'^2   ] = [F  ]

The printed Coriolis entry lacks r'; 2 M r r' theta' is the one that follows from the kinetic energy
T = M (r'^2 + r^2 theta'^2) / 2 (Lagrange), which this module implements.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import PositiveFloat

from pfnav.arrays import namespace
from pfnav.plants.base import Plant, PlantSpec
from pfnav.registry import register


@register("plant", "polar_arm")
class PolarArmSpec(PlantSpec):
    """Polar (theta, r) manipulator, gripper in the plane (vector_potential eq 20)."""

    type: Literal["polar_arm"] = "polar_arm"
    mass: PositiveFloat = 1.0

    state_names = ("theta", "r", "theta_dot", "r_dot")
    batch_fields = ("mass",)
    ablations = {
        "coriolis": "eq 20 without the Coriolis term 2 M r r' theta'",
        "coriolis_printed": "eq 20's Coriolis term as printed, 2 M r theta' (without r')",
        "coriolis_sign": "eq 20's Coriolis term with its sign flipped, -2 M r r' theta'",
        "centrifugal": "eq 20 without the centrifugal term -M r theta'^2",
        "inertia": "eq 20's configuration-dependent inertia M r^2 replaced by M (the r^2 dropped)",
    }

    def build(self, batch=None, world=None) -> PolarArm:
        return PolarArm(self.stacked(batch, "mass"), tuple(self.ablate))


class PolarArm(Plant):
    state_names = ("theta", "r", "theta_dot", "r_dot")
    control_names = ("tau", "F")
    task_names = ("x", "y")
    output_names = ("x", "y")

    def __init__(self, mass: np.ndarray, ablate: tuple[str, ...] = ()):
        self.mass = np.asarray(mass, dtype=float)
        # issue 18's ablations (PolarArmSpec.ablations), as constant factors read once here
        self.coriolis_factor = 0.0 if "coriolis" in ablate else -1.0 if "coriolis_sign" in ablate else 1.0
        self.coriolis_printed = "coriolis_printed" in ablate
        self.centrifugal_factor = 0.0 if "centrifugal" in ablate else 1.0
        self.inertia_r2 = "inertia" not in ablate

    def derivative(self, t, state, control):
        theta_dot, r, r_dot = state[:, 2], state[:, 1], state[:, 3]
        m = self.mass
        xp = namespace(state, control)
        coriolis = 2 * m * r * (1.0 if self.coriolis_printed else r_dot) * theta_dot * self.coriolis_factor
        theta_ddot = (control[:, 0] - coriolis) / (m * r**2 if self.inertia_r2 else m)
        r_ddot = (control[:, 1] + self.centrifugal_factor * m * r * theta_dot**2) / m
        return xp.stack([theta_dot, r_dot, theta_ddot, r_ddot], axis=1)

    def task_position(self, state):
        theta, r = state[:, 0], state[:, 1]
        xp = namespace(state)
        return xp.stack([r * xp.cos(theta), r * xp.sin(theta)], axis=1)

    def jacobian(self, state):
        theta, r = state[:, 0], state[:, 1]
        xp = namespace(state)
        c, s = xp.cos(theta), xp.sin(theta)
        return xp.stack([xp.stack([-r * s, c], axis=1), xp.stack([r * c, s], axis=1)], axis=1)

    def task_velocity(self, state):
        return namespace(state).einsum("bdm,bm->bd", self.jacobian(state), state[:, 2:4])

    def configuration_from_task(self, position):
        return np.stack([np.arctan2(position[:, 1], position[:, 0]), np.hypot(position[:, 0], position[:, 1])], axis=1)

    def outputs(self, state):
        return self.task_position(state)

"""Mobile robot steered by its heading-direction and path-velocity dynamics (attractor_dynamics eqs 16-17).

States (x, y, phi, v): x' = v cos phi, y' = v sin phi, phi' = u_phi, v' = u_v. The controls are the rates
of the behavioural variables themselves: the heading-rate terms (NLAD eq 23, PFM eqs 14-15) and the
path-velocity terms (eq 24, eq 27) add up into u_phi and u_v.
"""

from __future__ import annotations

from typing import ClassVar, Literal

from pfnav.arrays import namespace
from pfnav.plants.base import PlantSpec
from pfnav.plants.vehicle import PlanarVehicle
from pfnav.registry import register


@register("plant", "heading_robot")
class HeadingRobotSpec(PlantSpec):
    """Robot with heading phi and path velocity v as states, controlled by their rates (eqs 16-17)."""

    type: Literal["heading_robot"] = "heading_robot"

    state_names = ("x", "y", "phi", "v")
    ablations: ClassVar[dict[str, str]] = {
        "heading_clockwise": "angle convention: phi measured clockwise in the kinematics (y' = -v sin phi) while "
                             "the heading laws use the paper's counter-clockwise external referential",
    }

    def build(self, batch=None, world=None) -> HeadingRobot:
        return HeadingRobot(clockwise=self.ablated("heading_clockwise"))


class HeadingRobot(PlanarVehicle):
    state_names = ("x", "y", "phi", "v")
    control_names = ("phi_rate", "v_rate")

    def __init__(self, clockwise: bool = False):
        self.turn = -1.0 if clockwise else 1.0

    def derivative(self, t, state, control):
        xp = namespace(state, control)
        phi, v = state[:, 2], state[:, 3]
        return xp.stack([v * xp.cos(phi), self.turn * v * xp.sin(phi), control[:, 0], control[:, 1]], axis=1)

    def jacobian(self, state):
        """d(x', y') / d(phi, v): the velocity Jacobian (heading terms do not use ``to_generalized``)."""
        xp = namespace(state)
        phi, v = state[:, 2], state[:, 3]
        c, s = xp.cos(phi), xp.sin(phi)
        return xp.stack([xp.stack([-v * s, c], axis=1), xp.stack([v * c, s], axis=1)], axis=1)

    def configuration_from_task(self, position):
        raise NotImplementedError("heading_robot has no inverse kinematics: use heading terms, not joint PD")

"""What the planar vehicles share: states laid out (x, y, phi, v, ...), task space (x, y)."""

from __future__ import annotations

import numpy as np

from pfnav.arrays import namespace
from pfnav.plants.base import Plant


class PlanarVehicle(Plant):
    """A vehicle moving along its heading phi at path speed v: (x', y') = v (cos phi, sin phi)."""

    task_names = ("x", "y")

    def heading(self, state: np.ndarray) -> np.ndarray:
        return state[:, 2]

    def speed(self, state: np.ndarray) -> np.ndarray:
        return state[:, 3]

    def task_position(self, state):
        return state[:, 0:2]

    def task_velocity(self, state):
        phi, v = state[:, 2], state[:, 3]
        xp = namespace(state)
        return xp.stack([v * xp.cos(phi), v * xp.sin(phi)], axis=1)

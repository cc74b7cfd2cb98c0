"""The plant contract shared by every robot model.

A plant integrates ``state' = derivative(t, state, control)`` for a batch of states ``(B, n)`` with
generalized forces ``(B, m)``. Its task space (where goals, obstacles and Cartesian control terms live)
is given by ``task_position``/``task_velocity`` ``(B, d)`` and the Jacobian ``(B, d, m)`` that maps task
forces to generalized forces through its transpose.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from pfnav.arrays import namespace
from pfnav.registry import ComponentSpec


class PlantSpec(ComponentSpec):
    """Base of plant specs."""

    state_names: ClassVar[tuple[str, ...]] = ()


class Plant:
    """Batched dynamics. Subclasses set the name tuples and implement the methods."""

    state_names: tuple[str, ...] = ()
    control_names: tuple[str, ...] = ()
    task_names: tuple[str, ...] = ()
    output_names: tuple[str, ...] = ()  # extra logged outputs (e.g. a gripper's x, y)

    @property
    def n_states(self) -> int:
        return len(self.state_names)

    @property
    def n_controls(self) -> int:
        return len(self.control_names)

    def derivative(self, t: float, state: np.ndarray, control: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def task_position(self, state: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def task_velocity(self, state: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def jacobian(self, state: np.ndarray) -> np.ndarray:
        """d(task position)/d(configuration), shape ``(B, d, m)``."""
        raise NotImplementedError

    def configuration_from_task(self, position: np.ndarray) -> np.ndarray:
        """Inverse kinematics, ``(B, d) -> (B, m)``, for joint-space goal terms."""
        raise NotImplementedError

    def outputs(self, state: np.ndarray) -> np.ndarray:
        return namespace(state).zeros((state.shape[0], 0))

    def to_generalized(self, state: np.ndarray, task_force: np.ndarray) -> np.ndarray:
        """Map a task-space force ``(B, d)`` to generalized forces ``(B, m)``: ``J^T f``."""
        return namespace(state, task_force).einsum("bdm,bd->bm", self.jacobian(state), task_force)

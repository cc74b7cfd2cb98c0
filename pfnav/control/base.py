"""The control-term contract.

A term maps ``(t, state[B, n]) -> generalized force[B, m]``. It is built from its spec (and the batch of
specs of one sweep chunk) with the :class:`World` it acts in, and carries the name of its CSV column
``u_<name>``. The controller is the plain sum of its terms, so removing one is removing one YAML line.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from pfnav.registry import ComponentSpec


@dataclass
class World:
    """What a term may know besides the state: the plant, the goal and the obstacles."""

    plant: Any
    goal: np.ndarray  # (B, d) task-space goal
    obstacles: list = field(default_factory=list)
    seed: int = 0
    point_indices: np.ndarray | None = None  # global sweep index of each batch row (seeding noise)
    sim: Any = None  # the SimSpec (dt, t_final) for terms that pre-draw a time signal, e.g. noise
    # what several terms of one system derive alike (e.g. a band's partition), computed once per build
    shared: dict = field(default_factory=dict)


class TermSpec(ComponentSpec):
    """Base of control-term specs; ``name`` labels the term's CSV column (default: its type)."""

    name: str | None = None

    @classmethod
    def example_plant(cls):
        """The plant spec the component test builds this term with (None: the 1-D point mass)."""
        return None

    @property
    def label(self) -> str:
        return self.name or self.type  # type: ignore[attr-defined]


class Term:
    """A built control term; subclasses implement ``__call__``."""

    name: str = "term"

    def __call__(self, t: float, state: np.ndarray) -> np.ndarray:
        raise NotImplementedError

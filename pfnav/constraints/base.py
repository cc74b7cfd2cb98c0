"""The constraint contract: a signed margin (negative = violated) and an optional PPC term."""

from __future__ import annotations

import numpy as np

from pfnav.control.base import Term
from pfnav.registry import ComponentSpec


class ConstraintSpec(ComponentSpec):
    """Base of constraint specs; ``name`` labels the constraint and its PPC column."""

    name: str | None = None


class Constraint:
    name: str = "constraint"

    def margin(self, state: np.ndarray) -> np.ndarray:
        """Signed distance to the boundary, ``(B,)``; negative when the constraint is violated."""
        raise NotImplementedError

    def term(self) -> Term | None:
        """The penetration-prevention control of this constraint, if it has one."""
        return None

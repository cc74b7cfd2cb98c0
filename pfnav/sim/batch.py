"""A sweep chunk as one validated spec plus per-point arrays of its batch fields (no model per point).

``SpecBatch`` holds the chunk's representative spec and, for every swept batch field, the values of all
points, keyed by the field's spec path (``constraints[0].ppc.width``, ``initial.x``, ``controller.goal[1]``).
Components receive a :class:`FieldBatch` in place of a list of specs; ``ComponentSpec.stacked`` reads it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np


def _dotted(obj: Any, path: str) -> Any:
    for part in path.split("."):
        obj = getattr(obj, part)
    return obj


_ELEMENT = re.compile(r"^(\w+)\[(-?\d+)\]$")


def with_values(spec, values: dict[str, float]):
    """A copy of a (frozen) component spec with dotted fields replaced (values already checked); a name may
    end in an element of a tuple field (``center[0]``)."""
    nested: dict[str, dict[str, float]] = {}
    update = {}
    for name, value in values.items():
        head, _, rest = name.partition(".")
        element = _ELEMENT.match(head)
        if rest:
            nested.setdefault(head, {})[rest] = value
        elif element:
            field_name, k = element.group(1), int(element.group(2))
            items = list(update.get(field_name, getattr(spec, field_name)))
            items[k] = value
            update[field_name] = tuple(items)
        else:
            update[head] = value
    for head, inner in nested.items():
        update[head] = with_values(getattr(spec, head), inner)
    return spec.model_copy(update=update)


class FieldBatch(Sequence):
    """The specs of one component over a batch: the representative plus arrays of its varied fields."""

    def __init__(self, spec, size: int, values: dict[str, np.ndarray]):
        self.spec, self.size, self.values = spec, size, values

    def __len__(self) -> int:
        return self.size

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(*index.indices(self.size))]
        if not self.values:
            return self.spec
        return with_values(self.spec, {name: float(v[index]) for name, v in self.values.items()})

    def stacked_values(self, name: str) -> np.ndarray:
        """``name`` over the batch, ``(B,)`` or ``(B, k)``; a tuple field takes swept elements (``name[k]``)."""
        if name in self.values:
            return np.asarray(self.values[name], dtype=float)
        value = np.asarray(_dotted(self.spec, name), dtype=float)
        stacked = np.broadcast_to(value, (self.size, *value.shape)).copy()
        for key, column in self.values.items():
            if key.startswith(name + "[") and (element := _ELEMENT.match(key.rpartition(".")[2])):
                stacked[:, int(element.group(2))] = column
        return stacked


@dataclass
class SpecBatch:
    """One chunk: ``spec`` (validated) and ``values`` (spec path -> (B,) array) of its batch fields."""

    spec: Any
    size: int
    values: dict[str, np.ndarray] = field(default_factory=dict)

    def _component_values(self, prefix: str) -> dict[str, np.ndarray]:
        start = prefix + "."
        return {path[len(start):]: v for path, v in self.values.items() if path.startswith(start)}

    def component(self, prefix: str, spec) -> FieldBatch:
        """``prefix``: ``plant``, ``controller.terms[i]`` or ``constraints[i]``."""
        return FieldBatch(spec, self.size, self._component_values(prefix))

    def initial(self, state_names) -> np.ndarray:
        base = np.array([[self.spec.initial.get(n, 0.0) for n in state_names]], dtype=float)
        initial = np.repeat(base, self.size, axis=0)
        for k, name in enumerate(state_names):
            if f"initial.{name}" in self.values:
                initial[:, k] = self.values[f"initial.{name}"]
        return initial

    def goal(self, n_task: int) -> np.ndarray:
        base = np.array([self.spec.controller.goal or [0.0] * n_task], dtype=float)
        goal = np.repeat(base, self.size, axis=0)
        for k in range(goal.shape[1]):
            for path in (f"controller.goal[{k}]", f"controller.goal[{k - goal.shape[1]}]"):
                if path in self.values:
                    goal[:, k] = self.values[path]
        return goal

"""Build the batched system (plant, summed control terms, constraints, obstacles) from a batch of specs.

All specs of a batch share their structure (same component types and non-batch fields); their batch
fields become per-point parameter arrays of shape (B,) or (B, k).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from pfnav.arrays import namespace
from pfnav.control.base import Term, World
from pfnav.obstacles.obstacle import Obstacle
from pfnav.sim.batch import SpecBatch


@dataclass
class System:
    plant: object
    terms: list[Term]
    constraints: list
    obstacles: list[Obstacle]
    goal: np.ndarray  # (B, d)
    goal_tolerance: float
    initial: np.ndarray  # (B, n)
    term_names: list[str] = field(default_factory=list)
    # the same system over ``n >= B`` rows, the last point repeated (the compiled engine pads batches to a
    # multiple of its vector width, so that a point's bits do not depend on the batch it is in)
    padded: Callable[[int], System] | None = None

    def unpadded(self) -> System:
        """This system without its ``padded`` builder: integrated as it is (a single run), and the form the
        compiled engine traces (the builder is a closure over the specs, not part of the program)."""
        return dataclasses.replace(self, padded=None) if self.padded is not None else self

    def control_terms(self, t: float, state: np.ndarray) -> list[np.ndarray]:
        return [term(t, state) for term in self.terms]

    def control(self, t: float, state: np.ndarray) -> np.ndarray:
        """Total generalized force: the sum of the named terms."""
        return self.total(state, [term(t, state) for term in self.terms])

    def total(self, state: np.ndarray, controls: list[np.ndarray]) -> np.ndarray:
        """The sum of the terms' forces, always in the same order (so it is bit-reproducible); a new array."""
        if not controls:
            return namespace(state).zeros((state.shape[0], self.plant.n_controls))
        if len(controls) == 1:
            return controls[0] + 0.0  # a new array (+0.0 also turns a -0.0 into 0.0, as a sum from zero does)
        total = controls[0] + controls[1]
        for control in controls[2:]:
            total += control
        return total

    def derivative(self, t: float, state: np.ndarray) -> np.ndarray:
        return self.plant.derivative(t, state, self.control(t, state))

    @property
    def has_jacobian(self) -> bool:
        """Whether the plant gives ``derivative_jacobian(t, state, control, du_dx)`` (for solve_ivp's jac=)."""
        return hasattr(self.plant, "derivative_jacobian")

    def jacobian(self, t: float, state: np.ndarray) -> np.ndarray:
        """d(derivative)/d(state), (B, n, n): the plant's, given du/dx = the sum of each term's
        ``state_jacobian(t, state)`` (B, m, n); a term without one is differentiated numerically."""
        control_x = np.zeros((state.shape[0], self.plant.n_controls, state.shape[1]))
        for term in self.terms:
            exact = getattr(term, "state_jacobian", None)
            control_x += exact(t, state) if exact is not None else _term_jacobian(term, t, state)
        return self.plant.derivative_jacobian(t, state, self.control(t, state), control_x)


def _term_jacobian(term: Term, t: float, state: np.ndarray, eps: float = 1e-7) -> np.ndarray:
    """Central differences of one term, one state column at a time (the batch keeps its per-point
    parameters), (B, m, n)."""
    columns = []
    for j in range(state.shape[1]):
        step = np.zeros_like(state)
        step[:, j] = eps * np.maximum(1.0, np.abs(state[:, j]))
        columns.append((term(t, state + step) - term(t, state - step)) / (2 * step[:, j : j + 1]))
    return np.stack(columns, axis=2)


def build_system(specs: Sequence | SpecBatch, point_indices: Sequence[int] | None = None) -> System:
    """The batched system for ``specs``: a list of specs (one per batch row, identical structure), or a
    :class:`SpecBatch` (one spec plus arrays of its batch fields, what the sweep engine sends)."""
    if isinstance(specs, SpecBatch):
        first, size = specs.spec, specs.size

        def batch_of(prefix: str, getter):
            return specs.component(prefix, getter(first))
    else:
        first, size = specs[0], len(specs)

        def batch_of(prefix: str, getter):
            return [getter(s) for s in specs]

    plant = first.plant.build(batch_of("plant", lambda s: s.plant))
    n_task = len(plant.task_names)
    if isinstance(specs, SpecBatch):
        goal, initial = specs.goal(n_task), specs.initial(plant.state_names)
    else:
        goal = np.array([s.controller.goal or [0.0] * n_task for s in specs], dtype=float)
        initial = np.array([[s.initial.get(n, 0.0) for n in plant.state_names] for s in specs], dtype=float)
    obstacles = [  # shapes and motions take their batch fields per point (obstacles[i].shape.radius ...)
        Obstacle(o.name or f"obstacle{i}", o.shape, o.motion,
                 o.shape.build(batch_of(f"obstacles[{i}].shape", lambda s, i=i: s.obstacles[i].shape)),
                 o.motion.build(batch_of(f"obstacles[{i}].motion", lambda s, i=i: s.obstacles[i].motion)))
        for i, o in enumerate(first.obstacles)
    ]
    indices = np.arange(size) if point_indices is None else np.asarray(point_indices)
    world = World(plant=plant, goal=goal, obstacles=obstacles, seed=first.sim.seed, point_indices=indices,
                  sim=first.sim)
    terms = [
        spec.build(batch_of(f"controller.terms[{i}]", lambda s, i=i: s.controller.terms[i]), world)
        for i, spec in enumerate(first.controller.terms)
    ]
    constraints = [
        spec.build(batch_of(f"constraints[{i}]", lambda s, i=i: s.constraints[i]), world)
        for i, spec in enumerate(first.constraints)
    ]
    terms += [term for c in constraints if (term := c.term()) is not None]
    names = [term.name for term in terms]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        raise ValueError(f"control terms need distinct names; repeated: {duplicates} (set `name:` on them)")
    def padded(n: int) -> System:
        extra = n - size
        if isinstance(specs, SpecBatch):
            values = {k: np.concatenate([v, np.repeat(v[-1:], extra, axis=0)]) for k, v in specs.values.items()}
            more = SpecBatch(specs.spec, n, values)
        else:
            more = [*specs, *[specs[-1]] * extra]
        return build_system(more, np.concatenate([indices, np.repeat(indices[-1:], extra)]))

    return System(
        padded=padded,
        plant=plant,
        terms=terms,
        constraints=constraints,
        obstacles=obstacles,
        goal=goal,
        goal_tolerance=first.controller.goal_tolerance,
        initial=initial,
        term_names=names,
    )

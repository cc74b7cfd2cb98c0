"""Plan a sweep: validate its structure once, check the points' batch-field values as arrays, chunk.

A swept path is an *array path* when it names a batch field of a component (``plant.mass``,
``controller.terms[0].kd``, ``constraints[0].ppc.width``, an obstacle's ``obstacles[1].shape.radius`` or
``obstacles[0].motion.phase``, a tuple's element ``obstacles[1].shape.center[0]``), a start state
(``initial.x``) or a goal coordinate (``controller.goal[1]``) and all its values are numbers; every other
path is *structural*. Points with equal structural values form a group: one full spec per group is built
and validated (the group's first point that validates). A point's array values are then checked against the
pydantic type and bounds of their fields, all points at once, plus the checks that read them (component model
validators, the eq 14 velocity-PPC conflict, a start or goal inside an obstacle), once per distinct
value. A point that fails is recorded failed with the reason; the others run.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from typing import Annotated, Any

import numpy as np

from pfnav.sim.batch import with_values
from pfnav.spec.errors import SpecError

_COMPONENT = re.compile(r"^(plant|controller\.terms\[\d+\]|constraints\[\d+\]|obstacles\[\d+\]\.(?:shape|motion))"
                        r"\.([A-Za-z_][\w.]*(?:\[-?\d+\])?)$")
_INITIAL = re.compile(r"^initial\.(\w+)$")
_GOAL = re.compile(r"^controller\.goal\[(-?\d+)\]$")

MEMORY_BUDGET = 64 * 2**20  # bytes per chunk (stored samples + working arrays)
MIN_BATCH, EFFICIENT_BATCH, MAX_BATCH, TARGET_CHUNKS = 32, 4096, 8192, 8


@dataclass
class Group:
    """Points that share their structure: one validated spec for all of them."""

    spec: Any
    data: dict  # the resolved spec mapping sent to workers
    key: str  # content hash of ``data``
    indices: np.ndarray  # points of the group that passed their checks


@dataclass
class SweepPlan:
    n: int
    columns: dict[str, np.ndarray]  # path -> value of every point
    array_paths: list[str]
    groups: list[Group] = field(default_factory=list)
    failures: dict[int, str] = field(default_factory=dict)
    chunks: list[tuple[int, np.ndarray]] = field(default_factory=list)  # (group, point indices)
    batch_size: int = 0

    def values(self, indices: np.ndarray) -> np.ndarray:
        """The array-path values of ``indices`` as a (B, P) float array."""
        if not self.array_paths:
            return np.empty((len(indices), 0))
        return np.stack([np.asarray(self.columns[p][indices], dtype=float) for p in self.array_paths], axis=1)

    def chunk_key(self, group: int, values: np.ndarray, keep_rows: np.ndarray) -> str:
        """Content hash of a chunk (journal key): its group's spec hash, the array paths, its points' (B, P)
        array values in order (``values``, from :meth:`values`) and which rows keep their time series. One
        hash over the bytes, not one per point (50,000 points: milliseconds, not a second)."""
        digest = hashlib.sha256(self.groups[group].key.encode() + json.dumps(self.array_paths).encode())
        digest.update(np.ascontiguousarray(values, dtype=float).tobytes())
        digest.update(b"|" + np.asarray(keep_rows, dtype=np.int64).tobytes())
        return digest.hexdigest()


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.floating, np.integer)) and not isinstance(value, (bool, np.bool_))


def _codes(column: np.ndarray) -> np.ndarray:
    """Integer codes of equal values (structural grouping)."""
    if column.dtype != object:
        return np.unique(column, return_inverse=True)[1]
    seen: dict[str, int] = {}
    by_id: dict[int, int] = {}
    codes = np.empty(len(column), dtype=np.int64)
    for i, value in enumerate(column):
        code = by_id.get(id(value))
        if code is None:
            code = seen.setdefault(json.dumps(value, sort_keys=True, default=str), len(seen))
            by_id[id(value)] = code
        codes[i] = code
    return codes


def build_plan(spec, data: dict, source: str, columns: dict[str, np.ndarray], n: int) -> SweepPlan:
    """Groups, failed points and chunks of the sweep of ``spec`` (``data``: its resolved mapping)."""
    from pfnav.spec.load import set_path
    from pfnav.spec.model import validate_spec

    base = copy.deepcopy(data)
    base.pop("sweep", None)
    base["expect"], base["figures"] = [], []
    paths = list(columns)
    for path in paths:  # every path must resolve (once, not per point)
        try:
            set_path(copy.deepcopy(base), path, _python(columns[path][0]))
        except (ValueError, KeyError, IndexError) as exc:
            raise SpecError(source, f"field `sweep`: path {path!r} does not resolve: {exc}") from None
    array_paths = [p for p in paths if _array_candidate(p, columns[p], paths) and _batch_field(spec, p)]
    structural = [p for p in paths if p not in array_paths]
    plan = SweepPlan(n, columns, array_paths)
    if structural:
        stacked = np.stack([_codes(columns[p]) for p in structural], axis=1)
        _, first, group_of = np.unique(stacked, axis=0, return_index=True, return_inverse=True)
        group_of = np.asarray(group_of).ravel()
        order = np.argsort(first, kind="stable")  # groups numbered by their first point
        rank = np.empty_like(order)
        rank[order] = np.arange(len(order))
        group_of = rank[group_of]
        members = [np.flatnonzero(group_of == g) for g in range(len(order))]
    else:
        members = [np.arange(n)]

    def point_data(i: int) -> dict:
        point = copy.deepcopy(base)
        for path in paths:
            set_path(point, path, _python(columns[path][i]))
        return point

    for indices in members:
        group_spec, rejected = None, []
        for i in indices:
            candidate = point_data(int(i))
            try:
                group_spec = validate_spec(candidate, f"{source} (sweep point {i})")
                break
            except SpecError as exc:
                if i == 0 and "unknown field" in exc.message:
                    raise SpecError(source, f"field `sweep`: {exc.message}") from None
                plan.failures[int(i)] = exc.message
                rejected.append(i)
        if group_spec is None:
            continue
        from pfnav.spec.model import spec_to_dict

        resolved = spec_to_dict(group_spec)
        key = hashlib.sha256(json.dumps(resolved, sort_keys=True).encode()).hexdigest()
        remaining = indices[~np.isin(indices, rejected)]
        failures = check_values(group_spec, plan, remaining, source)
        plan.failures.update(failures)
        valid = remaining[~np.isin(remaining, list(failures))]
        plan.groups.append(Group(group_spec, resolved, key, valid))
    if spec.analysis is not None:
        plan.batch_size = 1  # analyses run point by point (each a chunk: parallel, resumable)
    else:
        plan.batch_size = spec.sim.batch_size or auto_batch_size(spec, n)
    for g, group in enumerate(plan.groups):
        plan.chunks += [(g, part) for part in split_evenly(group.indices, plan.batch_size)]
    plan.chunks.sort(key=lambda chunk: int(chunk[1][0]))
    return plan


def _array_candidate(path: str, column: np.ndarray, paths: list[str]) -> bool:
    if column.dtype == object:
        if not all(_is_number(v) for v in {id(v): v for v in column}.values()):
            return False
    match = _COMPONENT.match(path)
    if match:  # the component's own type (or a whole list) swept as well: structural
        prefix = match.group(1)
        return not any(q != path and (q == f"{prefix}.type" or prefix.startswith(q + ".") or
                                      prefix.startswith(q + "[") or q == prefix) for q in paths)
    return bool(_INITIAL.match(path) or _GOAL.match(path))


def _batch_field(spec, path: str) -> bool:
    """A component path is an array path only if it names a batch field (others, e.g. a tentacle arm's
    ``plant.segments``, which sets the state's size, are structural), as the module docstring says. A
    nested field (a grown shape's ``shape.radius``) is its owner's; a tuple element (``center[0]``) its
    field's."""
    target = _component(spec, path)
    if target is None:
        return True
    component, name = target[0], re.sub(r"\[-?\d+\]$", "", target[2])
    if name in type(component).batch_fields:  # batch_fields may name dotted paths (``ppc.width``)
        return True
    *parents, leaf = name.split(".")
    owner = component
    for part in parents:
        owner = getattr(owner, part, None)
    return leaf in getattr(type(owner), "batch_fields", ())


def _python(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value


def _component(spec, path: str):
    """(component spec, its prefix, field) for a component array path, else None."""
    match = _COMPONENT.match(path)
    if not match:
        return None
    prefix, name = match.groups()
    if prefix == "plant":
        return spec.plant, prefix, name
    if prefix.startswith("obstacles"):
        obstacle = spec.obstacles[int(prefix[prefix.index("[") + 1 : prefix.index("]")])]
        return getattr(obstacle, prefix.rpartition(".")[2]), prefix, name
    index = int(prefix[prefix.index("[") + 1 : -1])
    items = spec.controller.terms if prefix.startswith("controller") else spec.constraints
    return items[index], prefix, name


def _field_info(component, name: str):
    *parents, leaf = name.split(".")
    owner = component
    for part in parents:
        owner = getattr(owner, part)
    return type(owner).model_fields.get(leaf)


def check_values(spec, plan: SweepPlan, indices: np.ndarray, source: str = "sweep") -> dict[int, str]:
    """Failed points of a group (index -> reason) from their array-path values."""
    from pydantic import TypeAdapter, ValidationError

    failures: dict[int, str] = {}
    if not len(indices) or not plan.array_paths:
        return failures

    def fail(points, message):
        for i in points:
            failures.setdefault(int(i), f"invalid experiment spec: {message}")

    by_component: dict[str, list[str]] = {}
    for path in plan.array_paths:
        values = np.asarray(plan.columns[path][indices], dtype=float)
        bad = ~np.isfinite(values)
        fail(indices[bad], f"field `{path}`: expected a finite number")
        target = _component(spec, path)
        if target is None:
            continue
        component, prefix, name = target
        if not _batch_field(spec, path):
            raise SpecError(source, f"field `sweep`: `{path}` is not a batch field of {type(component).__name__}")
        by_component.setdefault(prefix, []).append(path)
        info = _field_info(component, name)
        if info is None:
            continue
        item = Annotated[(info.annotation, *info.metadata)] if info.metadata else info.annotation
        adapter = TypeAdapter(list[item])
        unique, inverse = np.unique(values, return_inverse=True)
        try:
            adapter.validate_python(unique.tolist())
        except ValidationError as exc:
            for error in exc.errors(include_url=False):
                k = error["loc"][0]
                points = indices[np.asarray(inverse).ravel() == k]
                fail(points, f"field `{path}`: {error['msg']} (got {unique.tolist()[k]!r})")
    for prefix, paths in by_component.items():
        component, _, _ = _component(spec, paths[0])
        _check_combinations(spec, plan, indices, prefix, component, paths, fail)
    if spec.obstacles and any(_INITIAL.match(p) or _GOAL.match(p) or p.startswith("obstacles[")
                              for p in plan.array_paths):
        _check_placement(spec, plan, indices, fail)
    return failures


def _check_combinations(spec, plan, indices, prefix, component, paths, fail) -> None:
    """Component model validators and the eq 14 conflict, once per distinct combination of values."""
    from pydantic import ValidationError

    cls = type(component)
    # an obstacle's shape or motion: validated whole (a grown shape's inner shape has its own validators)
    validators = bool(cls.__pydantic_decorators__.model_validators) or prefix.startswith("obstacles")
    conflicts = prefix.startswith("constraints") and hasattr(component, "conflicts_with_position_ppc")
    if not (validators or conflicts):
        return
    values = plan.values(indices)[:, [plan.array_paths.index(p) for p in paths]]
    unique, inverse = np.unique(values, axis=0, return_inverse=True)
    inverse = np.asarray(inverse).ravel()
    names = [p[len(prefix) + 1 :] for p in paths]
    for k, row in enumerate(unique):
        if not np.all(np.isfinite(row)):
            continue
        try:
            built = with_values(component, dict(zip(names, row.tolist(), strict=True)))
            if validators:
                built = cls.model_validate(built.model_dump())
            if conflicts:
                index = int(prefix[prefix.index("[") + 1 : -1])
                constraints = [built if j == index else c for j, c in enumerate(spec.constraints)]
                spec.model_copy(update={"constraints": constraints})._check_velocity_conflicts()
        except ValidationError as exc:
            fail(indices[inverse == k], f"field `{prefix}`: {exc.errors(include_url=False)[0]['msg']}")
        except ValueError as exc:
            message = str(exc)
            fail(indices[inverse == k], f"field `{prefix}`: {message}")


def _check_placement(spec, plan, indices, fail) -> None:
    """A start or goal inside an obstacle (the spec's own check, over the group's points at once)."""
    from pfnav.sim.batch import SpecBatch

    values = {p: np.asarray(plan.columns[p][indices], dtype=float) for p in plan.array_paths}
    batch = SpecBatch(spec, len(indices), values)
    plant = spec.plant.build()
    start = plant.task_position(batch.initial(plant.state_names))
    goal = batch.goal(len(plant.task_names)) if spec.controller.goal else None
    for index, obstacle in enumerate(spec.obstacles):
        label = obstacle.name or f"obstacles[{index}]"
        geometry = obstacle.shape.build(batch.component(f"obstacles[{index}].shape", obstacle.shape))
        offset = obstacle.motion.build(batch.component(f"obstacles[{index}].motion", obstacle.motion)).offset(0.0)
        if start.shape[1] == 2:
            inside = geometry.signed_distance(start - offset) < 0
            for k in np.flatnonzero(inside):
                fail([indices[k]], f"the start {start[k].tolist()} lies inside obstacle {label!r}")
        if goal is not None and goal.shape[1] == 2:
            inside = geometry.signed_distance(goal - offset) < 0
            for k in np.flatnonzero(inside):
                fail([indices[k]], f"the goal {goal[k].tolist()} lies inside obstacle {label!r}")


def split_evenly(indices: np.ndarray, batch_size: int) -> list[np.ndarray]:
    """``indices`` in the fewest chunks of at most ``batch_size`` points, their sizes differing by at most
    one (10 points at batch 3: 3, 3, 2, 2, not 3, 3, 3, 1), so that no chunk is a straggler."""
    if not len(indices):
        return []
    return np.array_split(indices, math.ceil(len(indices) / batch_size))


def balanced_count_above(k: float) -> int:
    """The smallest balanced chunk count >= ``k``: 1, 2 or a multiple of 4. Equal chunks then share evenly
    among 1, 2 or 4 workers (7 chunks on 2 workers leave one worker a chunk behind: with few chunks, the
    last one runs on half the machine)."""
    k = max(1, math.ceil(k))
    return k if k <= 2 else 4 * math.ceil(k / 4)


def balanced_count_near(k: float) -> int:
    """The balanced chunk count nearest to ``k`` (the larger one on a tie)."""
    above = balanced_count_above(k)
    below = {1: 1, 2: 1, 4: 2}.get(above, above - 4)
    return below if k - below < above - k else above


def auto_batch_size(spec, n: int, budget: int = MEMORY_BUDGET) -> int:
    """Points per chunk, from the number of points, the state size and a memory budget.

    Large sweeps: chunks of about EFFICIENT_BATCH points (numpy's ~1 us per call is then negligible against
    the work of a call). Small sweeps (< 2 x EFFICIENT_BATCH points, where a point is often costly): up to
    TARGET_CHUNKS chunks of at least MIN_BATCH points (at least 2 chunks, so two workers share any sweep).
    Either way the count is balanced (:func:`balanced_count_above`: 1, 2 or a multiple of 4, equal sizes
    by :func:`split_evenly`) and no chunk's stored samples (when time series are kept) and working arrays
    exceed ``budget``. The count depends on the spec and ``n`` only, never on the workers."""
    from pfnav.sim.simulate import record_times

    if n <= 1:
        return 1
    plant = spec.plant.build()
    n_samples = len(record_times(spec.sim)[0])
    keep = spec.sweep.kept_points(n) > 0 if spec.sweep else True
    columns = (plant.n_states + len(plant.output_names) + len(plant.task_names)
               + (len(spec.controller.terms) + len(spec.constraints) + 1) * plant.n_controls
               + len(spec.constraints) + len(spec.obstacles))
    per_point = 8 * 256 * plant.n_states + (8 * columns * n_samples if keep else 0)
    largest = max(1, min(budget // per_point, MAX_BATCH))
    if n >= 2 * EFFICIENT_BATCH:
        count = balanced_count_near(n / EFFICIENT_BATCH)
    else:
        count = next((c for c in (TARGET_CHUNKS, 4, 2) if n / c >= MIN_BATCH), 2)
    count = max(count, balanced_count_above(n / largest))
    return math.ceil(n / count)

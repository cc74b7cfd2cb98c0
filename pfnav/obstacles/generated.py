"""Generated obstacles: ``obstacles: [{generate: {...}}]`` becomes that many seeded, non-overlapping obstacles.

An entry with ``generate:`` is replaced, before the spec is validated, by concrete obstacles (circles,
rectangles, segments) drawn from ``seed``: centres uniform in ``region``, sizes uniform in their ranges,
each at least ``min_gap`` from every other obstacle (generated or given) and ``keep_out`` from the start
and the goal. The resolved config.yaml records the obstacles drawn, so a run is reproducible from it alone.
Every field is sweepable (``obstacles[0].generate.seed``, ``.count``): each value is a scene of its own.
Placement is rejection sampling; a scene that cannot be placed in ``max_tries`` draws is bad input (in a
sweep: that point fails, with the reason).

``robot: {radius: r}`` (the robot's footprint, a disc) is expanded the same way: every obstacle's shape is
grown by r (shape ``grown``), so ``collided``, ``min_clearance`` and every term that reads the obstacles see
the gap between the robot's disc and the obstacle, not its centre's. The resolved config records the grown
shapes (and no ``robot:``, which would grow them twice).
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import Field, NonNegativeFloat, PositiveInt, ValidationError, model_validator

from pfnav.spec.errors import SpecError, describe_validation_error
from pfnav.spec.model import Strict


class Region(Strict):
    low: tuple[float, float] = Field(description="lower-left corner of the centres' box [m]")
    high: tuple[float, float] = Field(description="upper-right corner [m]")

    @model_validator(mode="after")
    def _box(self):
        if not all(h > lo for lo, h in zip(self.low, self.high, strict=True)):
            raise ValueError(f"region: need low < high in x and y, got low {list(self.low)}, high {list(self.high)}")
        return self


class GenerateSpec(Strict):
    """How to draw a scene's obstacles (see the module docstring)."""

    count: PositiveInt | tuple[PositiveInt, PositiveInt] = Field(
        description="how many obstacles, or [min, max] for a count drawn uniformly (inclusive)")
    region: Region
    shapes: list[Literal["circle", "rectangle", "segment"]] = Field(["circle"], min_length=1,
                                                                   description="drawn with equal odds")
    radius: tuple[float, float] = Field((0.2, 0.5), description="circle radius [low, high] [m]")
    size: tuple[float, float] = Field((0.3, 1.0), description="rectangle width and height, each in [low, high] [m]")
    length: tuple[float, float] = Field((0.5, 2.0), description="segment length [low, high] [m] (any direction)")
    thickness: float = Field(0.05, gt=0.0, description="segment width [m]")
    min_gap: NonNegativeFloat = Field(0.1, description="least distance between two obstacles [m]")
    keep_out: NonNegativeFloat = Field(0.5, description="least distance of an obstacle from the start and the goal")
    seed: int = 0
    name: str = Field("generated", description="obstacles are named <name>_0, <name>_1, ...")
    motion: dict = Field(default_factory=lambda: {"type": "static"}, description="the motion of every obstacle")
    max_tries: PositiveInt = Field(10_000, le=1_000_000, description="draws before giving up")

    @model_validator(mode="after")
    def _ranges(self):
        for field in ("radius", "size", "length"):
            low, high = getattr(self, field)
            if not 0.0 < low <= high:
                raise ValueError(f"{field}: need 0 < low <= high, got [{low}, {high}]")
        if isinstance(self.count, tuple) and self.count[0] > self.count[1]:
            raise ValueError(f"count: need min <= max, got {list(self.count)}")
        return self


def _bounding_radius(shape: dict) -> tuple[np.ndarray, float]:
    """Centre and radius of a disc holding the shape (the non-overlap test is on these discs: conservative)."""
    if shape["type"] == "circle":
        return np.asarray(shape["center"], dtype=float), float(shape["radius"])
    if shape["type"] == "rectangle":
        centre = np.array([(shape["xmin"] + shape["xmax"]) / 2, (shape["ymin"] + shape["ymax"]) / 2])
        return centre, math.hypot(shape["xmax"] - shape["xmin"], shape["ymax"] - shape["ymin"]) / 2
    a, b = np.asarray(shape["a"], dtype=float), np.asarray(shape["b"], dtype=float)
    return (a + b) / 2, float(np.linalg.norm(b - a)) / 2 + shape["thickness"] / 2


def _draw_shape(kind: str, centre: np.ndarray, spec: GenerateSpec, rng: np.random.Generator) -> dict:
    if kind == "circle":
        return {"type": "circle", "center": centre.tolist(), "radius": float(rng.uniform(*spec.radius))}
    if kind == "rectangle":
        w, h = rng.uniform(*spec.size, size=2)
        return {"type": "rectangle", "xmin": float(centre[0] - w / 2), "xmax": float(centre[0] + w / 2),
                "ymin": float(centre[1] - h / 2), "ymax": float(centre[1] + h / 2)}
    length, angle = rng.uniform(*spec.length), rng.uniform(0.0, math.pi)
    half = 0.5 * length * np.array([math.cos(angle), math.sin(angle)])
    return {"type": "segment", "a": (centre - half).tolist(), "b": (centre + half).tolist(),
            "thickness": spec.thickness}


def generate(spec: GenerateSpec, avoid_points: list[np.ndarray], fixed: list[object]) -> list[dict]:
    """The obstacles of ``spec``: each ``keep_out`` from ``avoid_points`` (start, goal) and ``min_gap`` from
    the others and from the ``fixed`` shapes (built shape specs with ``signed_distance``)."""
    rng = np.random.default_rng(spec.seed)
    count = spec.count if isinstance(spec.count, int) else int(rng.integers(spec.count[0], spec.count[1] + 1))
    low, high = np.asarray(spec.region.low), np.asarray(spec.region.high)
    placed: list[tuple[dict, np.ndarray, float]] = []
    tries = 0
    while len(placed) < count:
        if tries >= spec.max_tries:
            raise ValueError(f"placed only {len(placed)} of {count} obstacles in {spec.max_tries} draws (region "
                             f"{list(spec.region.low)}-{list(spec.region.high)}, min_gap {spec.min_gap}, keep_out "
                             f"{spec.keep_out}): use a larger region, fewer or smaller obstacles, or a smaller gap")
        tries += 1
        kind = spec.shapes[int(rng.integers(len(spec.shapes)))]
        shape = _draw_shape(kind, rng.uniform(low, high), spec, rng)
        centre, radius = _bounding_radius(shape)
        if any(np.linalg.norm(centre - c) < radius + r + spec.min_gap for _, c, r in placed):
            continue
        built = _built(shape)
        if any(built.signed_distance(np.asarray(p, dtype=float)[None, :])[0] < spec.keep_out for p in avoid_points):
            continue
        if any(f.signed_distance(centre[None, :])[0] < radius + spec.min_gap for f in fixed):
            continue
        placed.append((shape, centre, radius))
    return [{"name": f"{spec.name}_{k}", "shape": shape, "motion": dict(spec.motion)}
            for k, (shape, _, _) in enumerate(placed)]


def _built(shape: dict):
    from pfnav.registry import lookup

    return lookup("shape", shape["type"]).model_validate(shape)


def has_generated(data) -> bool:
    obstacles = data.get("obstacles") if isinstance(data, dict) else None
    return isinstance(obstacles, list) and any(isinstance(o, dict) and "generate" in o for o in obstacles)


def expand_generated(data: dict, source: str, start_goal) -> dict:
    """``data`` with every ``generate:`` entry of ``obstacles`` replaced by the obstacles it draws.
    ``start_goal(data_without_generated) -> list of points`` gives the points to keep clear (the start and the
    goal in the plane; it validates the rest of the spec, so its errors come first)."""
    entries = data["obstacles"]
    fixed_entries = [o for o in entries if not (isinstance(o, dict) and "generate" in o)]
    avoid, fixed_specs = start_goal({**data, "obstacles": fixed_entries})
    expanded = []
    for index, entry in enumerate(entries):
        if not (isinstance(entry, dict) and "generate" in entry):
            expanded.append(entry)
            continue
        where = f"obstacles[{index}]"
        extra = sorted(set(entry) - {"generate"})
        if extra:
            raise SpecError(source, f"field `{where}`: a generated entry holds only `generate:`, got also {extra}")
        try:
            spec = GenerateSpec.model_validate(entry["generate"])
        except ValidationError as exc:
            raise SpecError(source, f"field `{where}.generate`: " + describe_validation_error(
                exc, entry["generate"], GenerateSpec)) from None
        try:
            drawn = generate(spec, avoid, fixed_specs)
        except ValueError as exc:
            raise SpecError(source, f"field `{where}.generate`: {exc}") from None
        fixed_specs = fixed_specs + [_built(o["shape"]) for o in drawn]  # a later generator avoids these too
        expanded += drawn
    return {**data, "obstacles": expanded}


def apply_footprint(data: dict, source: str) -> dict:
    """``data`` with ``robot: {radius: r}`` removed and every obstacle's shape grown by r."""
    robot = data.get("robot")
    rest = {k: v for k, v in data.items() if k != "robot"}
    if robot is None:
        return rest
    if not isinstance(robot, dict) or set(robot) != {"radius"}:
        raise SpecError(source, f"field `robot`: expected {{radius: R}} (the robot's footprint, a disc of radius "
                                f"R [m]), got {robot!r}")
    radius = robot["radius"]
    if isinstance(radius, bool) or not isinstance(radius, int | float) or not radius > 0:
        raise SpecError(source, f"field `robot.radius`: expected a positive number [m], got {radius!r}")
    obstacles = rest.get("obstacles") or []
    grown = []
    for index, obstacle in enumerate(obstacles):
        shape = obstacle.get("shape") if isinstance(obstacle, dict) else None
        if not isinstance(shape, dict):
            grown.append(obstacle)  # the model reports the malformed entry
            continue
        if shape.get("type") == "grown":
            raise SpecError(source, f"field `obstacles[{index}].shape`: already grown (`grown`), and `robot.radius` "
                                    "grows every obstacle: use one of the two")
        grown.append({**obstacle, "shape": {"type": "grown", "shape": shape, "by": float(radius)}})
    return {**rest, "obstacles": grown} if "obstacles" in rest else rest

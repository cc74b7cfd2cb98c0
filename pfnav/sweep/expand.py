"""Sweep expansion: grid (cartesian product), zip (lock-step lists) and seeded random points.

Paths are field paths of the spec (``constraints[0].ppc.width``, ``controller.goal[1]``). Points are
numbered in a fixed order, so a sweep's numbering does not depend on how it is executed.
"""

from __future__ import annotations

import itertools
from typing import Any

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, PositiveInt, model_validator


class RandomParameter(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self):
        if not self.high > self.low:
            raise ValueError(f"need low < high, got low={self.low}, high={self.high}")
        return self


class RandomSweep(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    n: PositiveInt
    seed: int = 0
    parameters: dict[str, RandomParameter]


class SweepSpec(BaseModel):
    """Points = product(grid) x zip rows x random draws (each part optional, at least one given)."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    grid: dict[str, list[Any]] = Field(default_factory=dict)
    zip: dict[str, list[Any]] = Field(default_factory=dict)
    random: RandomSweep | None = None
    save_timeseries: bool = True

    @model_validator(mode="after")
    def _shape(self):
        if not (self.grid or self.zip or self.random):
            raise ValueError("a sweep needs `grid`, `zip` or `random`")
        lengths = {len(values) for values in self.zip.values()}
        if len(lengths) > 1:
            raise ValueError(f"`zip` lists must have equal lengths, got {sorted(lengths)}")
        for path, values in {**self.grid, **self.zip}.items():
            if not values:
                raise ValueError(f"sweep values for `{path}` are empty")
        return self

    @property
    def paths(self) -> list[str]:
        random_paths = list(self.random.parameters) if self.random else []
        return [*self.grid, *self.zip, *random_paths]


def expand(sweep: SweepSpec) -> list[dict[str, Any]]:
    """Every point of the sweep as ``{path: value}``, in a fixed order."""
    grid_points = [dict(zip(sweep.grid, combo, strict=True)) for combo in itertools.product(*sweep.grid.values())]
    zip_points = [dict(zip(sweep.zip, row, strict=True)) for row in zip(*sweep.zip.values(), strict=True)]
    if sweep.random:
        rng = np.random.default_rng(sweep.random.seed)
        draws = {
            path: rng.uniform(p.low, p.high, sweep.random.n).tolist() for path, p in sweep.random.parameters.items()
        }
        random_points = [{path: values[i] for path, values in draws.items()} for i in range(sweep.random.n)]
    else:
        random_points = [{}]
    return [
        {**g, **z, **r}
        for g in (grid_points or [{}])
        for z in (zip_points or [{}])
        for r in random_points
    ]

"""Sweep expansion: grid (cartesian product), zip (lock-step lists) and seeded random points.

Paths are field paths of the spec (``constraints[0].ppc.width``, ``controller.goal[1]``). Points are
numbered in a fixed order, so a sweep's numbering does not depend on how it is executed.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, NonNegativeInt, PositiveInt, model_validator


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


class FirstPoints(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    first: NonNegativeInt = Field(description="keep the time series of points 0 .. first-1")


class SweepSpec(BaseModel):
    """Points = product(grid) x zip rows x random draws (each part optional, at least one given)."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    grid: dict[str, list[Any]] = Field(default_factory=dict)
    zip: dict[str, list[Any]] = Field(default_factory=dict)
    random: RandomSweep | None = None
    save_timeseries: bool | Literal["all", "none"] | FirstPoints = Field(
        "all", description="per-point runs/<i>/timeseries.csv: all | none | {first: K} (true/false: all/none)")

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

    def kept_points(self, n: int) -> int:
        """How many leading points keep their time series."""
        keep = self.save_timeseries
        if isinstance(keep, FirstPoints):
            return min(n, keep.first)
        return n if keep in (True, "all") else 0

    @property
    def paths(self) -> list[str]:
        random_paths = list(self.random.parameters) if self.random else []
        return [*self.grid, *self.zip, *random_paths]


def expand_columns(sweep: SweepSpec) -> tuple[int, dict[str, np.ndarray]]:
    """The points as columns ``{path: (N,) array}`` in a fixed order: product(grid) x zip rows x random
    draws, the last varying fastest. Grid and zip columns are object arrays of the YAML values (shared, so
    cheap); random columns are float arrays. Nothing per point is a Python object."""
    grid_sizes = [len(v) for v in sweep.grid.values()]
    n_grid = int(np.prod(grid_sizes)) if grid_sizes else 1
    n_zip = len(next(iter(sweep.zip.values()))) if sweep.zip else 1
    n_random = sweep.random.n if sweep.random else 1
    n = n_grid * n_zip * n_random
    point = np.arange(n)
    grid_index, rest = np.divmod(point, n_zip * n_random)
    zip_index, random_index = np.divmod(rest, n_random)
    columns: dict[str, np.ndarray] = {}
    codes = np.unravel_index(grid_index, grid_sizes) if grid_sizes else ()
    for (path, values), code in zip(sweep.grid.items(), codes, strict=True):
        columns[path] = _objects(values)[code]
    for path, values in sweep.zip.items():
        columns[path] = _objects(values)[zip_index]
    if sweep.random:
        rng = np.random.default_rng(sweep.random.seed)
        for path, p in sweep.random.parameters.items():
            columns[path] = rng.uniform(p.low, p.high, sweep.random.n)[random_index]
    return n, columns


def _objects(values: list) -> np.ndarray:
    array = np.empty(len(values), dtype=object)
    array[:] = values
    return array


def expand(sweep: SweepSpec) -> list[dict[str, Any]]:
    """Every point of the sweep as ``{path: value}``, in a fixed order (small sweeps, tests)."""
    n, columns = expand_columns(sweep)
    return [{path: _python(column[i]) for path, column in columns.items()} for i in range(n)]


def _python(value: Any) -> Any:
    return value.item() if isinstance(value, np.generic) else value

"""A metric, or a rate with its Wilson interval, against one or two swept parameters (from sweep.csv)."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, model_validator

from pfnav.analysis.claims import SYMBOL, _cell_value, compare, wilson_interval
from pfnav.figures.base import FigureContext, FigureSpec, new_figure
from pfnav.registry import register
from pfnav.spec.names import check_run_name


@register("figure", "sweep_metric")
class SweepMetricSpec(FigureSpec):
    """A sweep's metric (each point, and its mean or median per value) or the rate of points where
    ``metric op value`` holds (with 95 % Wilson intervals) against one swept parameter ``x``, or as a
    heat map over two (``x``, ``y``)."""

    type: Literal["sweep_metric"] = "sweep_metric"
    x: str = Field(description="a swept parameter (a path of `sweep:`), on the horizontal axis")
    y: str | None = Field(None, description="a second swept parameter: a heat map over (x, y)")
    metric: str = Field(description="a sweep.csv column (`pfnav list metrics`)")
    op: Literal["ge", "le", "gt", "lt", "eq"] | None = Field(None, description="with `value`: draw the rate "
                                                                               "of points where metric op value")
    value: float | bool | None = None
    aggregate: Literal["mean", "median", "min", "max"] = Field("median", description="the line (one x) or the "
                                                                                     "cell (x, y) of a metric")
    failed_points: Literal["fail", "exclude"] = Field("fail", description="a rate: a failed point counts as a "
                                                                          "non-success (fail) or not at all")
    run: str | None = Field(None, description="another sweep's results under --out (default: this run's)")
    log_x: bool = False

    @model_validator(mode="after")
    def _rate_or_metric(self):
        if (self.op is None) != (self.value is None):
            raise ValueError("a rate needs both `op` and `value` (or neither, to draw the metric itself)")
        if self.run is not None:
            check_run_name(self.run)
        return self

    def sweep_paths_read(self) -> list[str]:
        """The swept parameters this figure needs (checked against `sweep:` when the figure draws its own run)."""
        return [] if self.run is not None else [p for p in (self.x, self.y) if p is not None]

    def _success(self, row: dict) -> bool | None:
        """Whether ``row`` is a success; None if it does not count (a failed point, excluded)."""
        if row["status"] != "ok":
            return None if self.failed_points == "exclude" else False
        return compare(_cell_value(row.get(self.metric, "")), self.op, self.value, 0.0, 0.0)

    def draw(self, ctx: FigureContext):
        rows = ctx.table("sweep.csv", self.run)
        missing = [c for c in (self.x, self.y, self.metric) if c is not None and rows and c not in rows[0]]
        if missing:
            from pfnav.spec.errors import SpecError

            raise SpecError(str(ctx.run_path(self.run)), f"figure `{self.id}`: sweep.csv has no column "
                                                         f"{', '.join(map(repr, missing))}")
        if self.y is None:
            return self._line(rows)
        return self._heat_map(rows)

    def _label(self) -> str:
        if self.op is None:
            return self.metric
        return f"rate of {self.metric} {SYMBOL[self.op]} {self.value}"

    def _groups(self, rows, *keys):
        groups: dict[tuple, list[dict]] = {}
        for row in rows:
            groups.setdefault(tuple(_cell_value(row[k]) for k in keys), []).append(row)
        return dict(sorted(groups.items()))

    def _rate(self, rows) -> tuple[float, float, float, int]:
        outcomes = [s for s in map(self._success, rows) if s is not None]
        successes, trials = sum(outcomes), len(outcomes)
        low, high = wilson_interval(successes, trials)
        return (successes / trials if trials else np.nan), low, high, trials

    def _aggregate(self, rows) -> float:
        values = [_cell_value(r.get(self.metric, "")) for r in rows if r["status"] == "ok"]
        numbers = np.array([float(v) for v in values if v is not None], dtype=float)
        if not numbers.size:
            return np.nan
        return float({"mean": np.mean, "median": np.median, "min": np.min, "max": np.max}[self.aggregate](numbers))

    def _line(self, rows):
        fig, ax = new_figure(figsize=(6.4, 4.2))
        groups = self._groups(rows, self.x)
        xs = np.array([k[0] for k in groups], dtype=float)
        if self.op is not None:
            rates = np.array([self._rate(g) for g in groups.values()])
            ax.errorbar(xs, rates[:, 0], yerr=[rates[:, 0] - rates[:, 1], rates[:, 2] - rates[:, 0]], fmt="o-",
                        capsize=3, label="rate (95 % Wilson interval)")
            for x, (_, _, high, n) in zip(xs, rates, strict=True):
                ax.annotate(f"n={int(n)}", (x, high), textcoords="offset points", xytext=(0, 4), ha="center",
                            fontsize=7, color="0.4")
            ax.set_ylim(-0.03, 1.1)
        else:
            for key, group in groups.items():
                values = [_cell_value(r.get(self.metric, "")) for r in group if r["status"] == "ok"]
                values = [float(v) for v in values if v is not None]
                ax.plot([key[0]] * len(values), values, ".", color="0.6", ms=4)
            ax.plot(xs, [self._aggregate(g) for g in groups.values()], "o-", color="C0", label=self.aggregate)
            failed = sum(r["status"] != "ok" for r in rows)
            if failed:
                ax.plot([], [], " ", label=f"{failed} failed points not drawn")
        if self.log_x:
            ax.set_xscale("log")
        ax.set(xlabel=self.x, ylabel=self._label())
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
        return fig

    def _heat_map(self, rows):
        fig, ax = new_figure(figsize=(6.8, 4.8))
        groups = self._groups(rows, self.x, self.y)
        xs = sorted({k[0] for k in groups})
        ys = sorted({k[1] for k in groups})
        grid = np.full((len(ys), len(xs)), np.nan)
        for (x, y), group in groups.items():
            grid[ys.index(y), xs.index(x)] = self._rate(group)[0] if self.op is not None else self._aggregate(group)
        image = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis",
                          **({"vmin": 0.0, "vmax": 1.0} if self.op is not None else {}))
        middle = float(np.nanmean(grid)) if np.isfinite(grid).any() else 0.0
        for (j, i), cell in np.ndenumerate(grid):
            text = "-" if np.isnan(cell) else f"{cell:.0%}" if self.op is not None else f"{cell:.3g}"
            ax.text(i, j, text, ha="center", va="center", fontsize=7, color="w" if cell < middle else "k")
        ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs])
        ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys])
        ax.set(xlabel=self.x, ylabel=self.y)
        fig.colorbar(image, ax=ax, label=self._label() if self.op is not None else f"{self.aggregate} {self.metric}")
        return fig

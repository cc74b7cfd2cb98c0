"""Generic figures of time responses: response + phase plane, and sweep overlays."""

from __future__ import annotations

import difflib
from typing import Literal

from pydantic import Field, model_validator

from pfnav.figures.base import FigureContext, FigureSpec, new_figure
from pfnav.registry import register


def _label(name: str, labels: dict[str, str]) -> str:
    return labels.get(name, name)


@register("figure", "response_phase")
class ResponsePhaseSpec(FigureSpec):
    """Panel A: states vs time; panel B: phase plane (e.g. vector_potential Figs 3.1-3.3)."""

    type: Literal["response_phase"] = "response_phase"
    states: list[str] = ["x", "v"]
    phase: tuple[str, str] = ("x", "v")
    guides: dict[str, float] = Field(default_factory=dict, description="constraint lines, by column name")
    labels: dict[str, str] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _guides_are_drawn(self):
        drawn = [*self.states, *self.phase]
        for name in self.guides:
            if name not in drawn:
                close = difflib.get_close_matches(name, drawn, n=1)
                hint = f"; did you mean {close[0]!r}?" if close else ""
                raise ValueError(f"guide {name!r} names a column this figure does not draw (it draws "
                                 f"{sorted(set(drawn))}), so it would draw nothing{hint}")
        return self

    def columns_read(self) -> set[str]:
        """The columns of the run's own timeseries.csv this figure draws."""
        return {*self.states, *self.phase, *self.guides}

    def draw(self, ctx: FigureContext):
        series = ctx.timeseries()
        fig, (ax_time, ax_phase) = new_figure(1, 2, figsize=(11, 4.2))
        for name in self.states:
            line = ax_time.plot(series["t"], series[name], label=_label(name, self.labels))[0]
            if name in self.guides:
                ax_time.axhline(self.guides[name], color=line.get_color(), ls=":", lw=1,
                                label=f"{_label(name, self.labels)} bound")
        ax_time.axhline(0.0, color="0.7", lw=0.6)
        ax_time.set(xlabel="t [s]", title="A. Time domain response")
        ax_time.legend()
        x_name, y_name = self.phase
        ax_phase.plot(series[x_name], series[y_name], color="C3")
        ax_phase.plot(series[x_name][0], series[y_name][0], "ko", ms=4, label="start")
        for name, value in self.guides.items():
            if name == x_name:
                ax_phase.axvline(value, color="0.3", ls=":", lw=1)
            if name == y_name:
                ax_phase.axhline(value, color="0.3", ls=":", lw=1)
        ax_phase.set(xlabel=_label(x_name, self.labels), ylabel=_label(y_name, self.labels), title="B. Phase plane")
        ax_phase.legend()
        for ax in (ax_time, ax_phase):
            ax.grid(alpha=0.3)
        return fig


@register("figure", "sweep_overlay")
class SweepOverlaySpec(FigureSpec):
    """One column vs time for every sweep point, labelled by the swept value, with reference runs."""

    type: Literal["sweep_overlay"] = "sweep_overlay"
    column: str = "x"
    parameter: str = Field(description="the sweep path whose value labels each curve")
    parameter_label: str | None = None
    references: dict[str, str] = Field(default_factory=dict, description="legend label -> run name")
    ylabel: str | None = None
    zero_line: bool = True

    def columns_read(self) -> set[str]:
        return {self.column}

    def draw(self, ctx: FigureContext):
        fig, ax = new_figure(figsize=(7.5, 4.5))
        label = self.parameter_label or self.parameter
        for row, series in ctx.sweep_points():
            if series is None:
                continue
            ax.plot(series["t"], series[self.column], label=f"{label} = {float(row[self.parameter]):g}")
        for legend, run in self.references.items():
            reference = ctx.timeseries(run)
            ax.plot(reference["t"], reference[self.column], "k--", lw=1.2, label=legend)
        if self.zero_line:
            ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set(xlabel="t [s]", ylabel=self.ylabel or self.column)
        ax.grid(alpha=0.3)
        ax.legend()
        return fig

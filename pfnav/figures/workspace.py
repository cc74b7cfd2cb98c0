"""Figures in the plane of the task space: obstacles, the steering band's outer boundary Gamma_delta, the
gripper's path with its start and target (vector_potential Figs 6-10), optionally the joint torques, and a
map of sweep targets coloured by outcome."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pfnav.figures.base import FigureContext, FigureSpec, new_figure
from pfnav.registry import lookup, register

OUTCOME_COLOURS = {"reached": "tab:green", "collided": "tab:red", "not reached": "0.55"}


def _shapes(config: dict) -> list[tuple[str | None, object]]:
    return [(o.get("name"), lookup("shape", o["shape"]["type"]).model_validate(o["shape"]))
            for o in config.get("obstacles", [])]


def _band_widths(config: dict, name: str | None, single: bool) -> list[float]:
    """The widths of the steering bands that the config's terms put around obstacle ``name``."""
    widths = set()
    for term in config.get("controller", {}).get("terms", []):
        band = term.get("band") if isinstance(term, dict) else None
        if band and (band.get("obstacle") == name or (band.get("obstacle") is None and single)):
            widths.add(float(band["width"]))
    return sorted(widths)


def _plant(config: dict):
    return lookup("plant", config["plant"]["type"]).model_validate(config["plant"]).build()


def start_position(config: dict) -> np.ndarray | None:
    """The task-space position of the initial state (None if the task space is not the plane)."""
    plant = _plant(config)
    state = np.array([[config.get("initial", {}).get(n, 0.0) for n in plant.state_names]])
    position = plant.task_position(state)[0]
    return position if position.size == 2 else None


def draw_world(ax, config: dict, extent: tuple[float, float, float, float], resolution: int = 500) -> None:
    """Obstacles (filled) and each band's outer boundary Gamma_delta (dashed), on ``ax``."""
    import matplotlib.patches as patches

    shapes = _shapes(config)
    x = np.linspace(extent[0], extent[1], resolution)
    y = np.linspace(extent[2], extent[3], resolution)
    grid = np.stack(np.meshgrid(x, y, indexing="xy"), axis=-1).reshape(-1, 2)
    first = True
    for name, shape in shapes:
        sdf = shape.signed_distance(grid).reshape(len(y), len(x))
        if shape.type == "rectangle":
            ax.add_patch(patches.Rectangle((shape.xmin, shape.ymin), shape.xmax - shape.xmin, shape.ymax - shape.ymin,
                                           facecolor="0.55", edgecolor="k", zorder=2))
        else:
            ax.contourf(x, y, sdf, levels=[sdf.min() - 1, 0.0], colors=["0.55"], zorder=2)
        for width in _band_widths(config, name, len(shapes) == 1):
            ax.contour(x, y, sdf, levels=[width], colors="k", linestyles="--", linewidths=0.9, zorder=2)
            if first:
                ax.plot([], [], "k--", lw=0.9, label=f"band boundary $\\Gamma_\\delta$ ({width:g} m)")
                first = False


@register("figure", "workspace_path")
class WorkspacePathSpec(FigureSpec):
    """The task-space path with obstacles, band boundary, start and target; optional joint-torque panel."""

    type: Literal["workspace_path"] = "workspace_path"
    x: str = "x"
    y: str = "y"
    extent: tuple[float, float, float, float] = Field((-0.5, 6.8, -0.6, 2.6), description="xmin, xmax, ymin, ymax")
    torques: bool = Field(False, description="add a panel with the total generalized forces vs time")

    def draw(self, ctx: FigureContext):
        series = ctx.timeseries()
        config = ctx.config
        if self.torques:
            fig, (ax, ax_u) = new_figure(1, 2, figsize=(13, 4.6), gridspec_kw={"width_ratios": [1.5, 1]})
        else:
            fig, ax = new_figure(figsize=(8.5, 4.2))
        draw_world(ax, config, self.extent)
        ax.plot(series[self.x], series[self.y], color="C0", lw=1.4, zorder=3, label="gripper path")
        ax.plot(series[self.x][0], series[self.y][0], "ko", ms=6, zorder=4, label="start")
        goal = config.get("controller", {}).get("goal") or []
        if len(goal) == 2:
            ax.plot(*goal, "r*", ms=13, zorder=4, label="target")
        ax.set(xlim=self.extent[:2], ylim=self.extent[2:], xlabel=f"{self.x} [m]", ylabel=f"{self.y} [m]")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
        if self.torques:
            for name in _plant(config).control_names:
                ax_u.plot(series["t"], series[f"u_{name}"], label=f"{name} (total)")
            ax_u.axhline(0.0, color="0.5", lw=0.7)
            ax_u.set(xlabel="t [s]", ylabel="joint torque / force", title="joint controls")
            ax_u.grid(alpha=0.3)
            ax_u.legend()
        return fig


@register("figure", "workspace_targets")
class WorkspaceTargetsSpec(FigureSpec):
    """Sweep over targets: each target coloured by outcome (reached / collided / not reached)."""

    type: Literal["workspace_targets"] = "workspace_targets"
    x: str = Field("controller.goal[0]", description="sweep column of the target's x")
    y: str = Field("controller.goal[1]", description="sweep column of the target's y")
    extent: tuple[float, float, float, float] = (-0.5, 6.8, -0.6, 2.6)

    def draw(self, ctx: FigureContext):
        fig, ax = new_figure(figsize=(8.5, 4.2))
        draw_world(ax, ctx.config, self.extent)
        groups: dict[str, list[tuple[float, float]]] = {k: [] for k in OUTCOME_COLOURS}
        for row, _ in ctx.sweep_points():
            if row.get("collided") == "True":
                outcome = "collided"
            elif row.get("reached") == "True":
                outcome = "reached"
            else:
                outcome = "not reached"
            groups[outcome].append((float(row[self.x]), float(row[self.y])))
        total = sum(len(v) for v in groups.values())
        for outcome, points in groups.items():
            if points:
                p = np.asarray(points)
                ax.scatter(p[:, 0], p[:, 1], s=14, color=OUTCOME_COLOURS[outcome], zorder=3,
                           label=f"{outcome} ({len(points)}/{total})")
        start = start_position(ctx.config)
        if start is not None:
            ax.plot(*start, "ko", ms=6, label="start")
        ax.set(xlim=self.extent[:2], ylim=self.extent[2:], xlabel="x [m]", ylabel="y [m]")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
        return fig

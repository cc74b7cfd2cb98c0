"""Figures of the attractor_dynamics time simulations: Fig 7 (heading and attractors over time) and the
Fig-2 scenario comparison of the three controllers (trajectories in one plane). They read result files."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pfnav.figures.base import FigureContext, FigureSpec, new_figure
from pfnav.registry import register


@register("figure", "heading_attractors")
class HeadingAttractorsFigureSpec(FigureSpec):
    """Heading phi(t) (black) and the attractors over time as diamonds shaded by |f'| (attractor_dynamics Fig 7)."""

    type: Literal["heading_attractors"] = "heading_attractors"

    def draw(self, ctx: FigureContext):
        from pfnav.figures.heading_analysis import _Source
        from pfnav.output import read_csv

        source = _Source(ctx, "attractors.csv")
        series = read_csv(source.folder / "timeseries.csv")
        rows = [r for r in source.table("attractors.csv") if r["kind"] == "attractor"]
        t, phi = series["t"], series["phi"]
        ta = np.array([float(r["d"]) for r in rows])
        pa = np.array([float(r["phi"]) for r in rows])
        strength = np.abs(np.array([float(r["slope"]) for r in rows]))
        wrapped = np.pi - np.mod(np.pi - phi, 2 * np.pi)  # heading on (-180, 180], like the attractors
        phi = np.where(np.abs(np.diff(wrapped, prepend=wrapped[0])) > np.pi, np.nan, wrapped)  # no wrap lines
        fig, ax = new_figure(figsize=(8.5, 4.5))
        points = ax.scatter(ta, np.rad2deg(pa), c=strength, cmap="Greens", vmin=0, vmax=np.percentile(strength, 98),
                            marker="D", s=14, edgecolors="none", label="attractors", zorder=2)
        ax.plot(t, np.rad2deg(phi), color="black", lw=1.4, label="heading phi(t)", zorder=3)
        metrics = ctx.metrics() if source.row is None else {}
        tracking = metrics.get("tracking", {})
        if tracking.get("settle_time"):
            ax.axvline(tracking["settle_time"], color="0.5", ls=":", lw=1, label="settling time")
        drawn = (metrics.get("tracking_per_realisation") or [{}])[0]  # realisation 0 is the one drawn
        for k, (a, b) in enumerate(drawn.get("excursion_intervals", [])):
            ax.axvspan(a, b, color="tab:red", alpha=0.15, lw=0,
                       label=f"heading > {drawn['angle_deg']:g} deg from every attractor" if k == 0 else None)
        fig.colorbar(points, ax=ax, label="attractor strength |f'(phi*)| [1/s]")
        ax.set(xlabel="t [s]", ylabel="heading [deg]", ylim=(-185, 185), yticks=range(-180, 181, 45))
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
        return fig


@register("figure", "trajectories")
class TrajectoriesSpec(FigureSpec):
    """Robot paths of several runs in one plane with the obstacles and the target (Fig-2 comparison).

    A sweep run draws every point's path (thin) and counts its outcomes from sweep.csv: reached, collided
    (centre clearance below the robot radius ``robot_radius``) and trapped (>= ``trap_distance`` from
    the target at the end)."""

    type: Literal["trajectories"] = "trajectories"
    runs: dict[str, str] = Field(description="legend label -> run name (this run: its own name)")
    robot_radius: float = Field(0.2, description="m, for the collision count")
    trap_distance: float = Field(1.0, description="m, final distance to the target counted as trapped")
    rim_clearance_runs: tuple[str, ...] = Field((), description="runs whose obstacles are grown by the robot "
                                                "radius (min_clearance from the rim: collided below 0)")

    def _outcome(self, rows: list[dict], contact: float) -> str:
        def number(r, key):
            value = r.get(key, "")
            return float(value) if value not in ("", "None") else float("nan")

        n = len(rows)
        reached = sum(r.get("reached") == "True" for r in rows)
        collided = sum(number(r, "min_clearance") < contact for r in rows)
        trapped = sum(number(r, "final_goal_error") >= self.trap_distance for r in rows)
        return f"reached {reached}/{n}, collided {collided}/{n}, trapped {trapped}/{n}"

    def draw(self, ctx: FigureContext):
        import matplotlib.patches as patches

        fig, ax = new_figure(figsize=(8, 5.5))
        for (label, run), color in zip(self.runs.items(), ("tab:blue", "tab:orange", "tab:green", "tab:purple"),
                                       strict=False):
            if (ctx.run_path(run) / "sweep.csv").exists():
                points = ctx.sweep_points(run)
                contact = 0.0 if run in self.rim_clearance_runs else self.robot_radius
                paths = [series for _, series in points if series is not None]
                for k, series in enumerate(paths):
                    ax.plot(series["x"], series["y"], color=color, lw=0.7, alpha=0.6,
                            label=f"{label}: {self._outcome([r for r, _ in points], contact)}" if k == 0 else None)
                    ax.plot(series["x"][-1], series["y"][-1], "o", color=color, ms=3)
                continue
            series = ctx.timeseries(run)
            reached = ctx.metrics(run).get("reached")
            ax.plot(series["x"], series["y"], color=color, lw=1.6,
                    label=f"{label} ({'reaches the target' if reached else 'does not reach the target'})")
            ax.plot(series["x"][-1], series["y"][-1], "o", color=color, ms=5)
        for k, obstacle in enumerate(ctx.config.get("obstacles", [])):
            shape, grown = obstacle["shape"], self.robot_radius
            if shape["type"] == "grown":  # the obstacle itself and its growth by the robot radius
                shape, grown = shape["shape"], shape["by"]
            if shape["type"] == "circle":
                ax.add_patch(patches.Circle(shape["center"], shape["radius"], color="0.3"))
                ax.add_patch(patches.Circle(shape["center"], shape["radius"] + grown, fill=False, ls=":",
                                            color="0.3", label="collision: robot centre inside" if k == 0 else None))
        goal = ctx.config["controller"]["goal"]
        start = ctx.config["initial"]
        ax.plot(*goal, "*", color="gold", ms=16, mec="k", label="target")
        ax.plot(start["x"], start["y"], "ks", ms=6, label="start")
        ax.set(xlabel="x [m]", ylabel="y [m]", aspect="equal")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.18), ncol=1)
        return fig

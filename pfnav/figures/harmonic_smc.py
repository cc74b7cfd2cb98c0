"""harmonic_smc figures: the trajectory with robot and obstacles at instants t0..t7 (Fig 4), and panels of
logged reference quantities vs time (Figs 5-8) read from the run's ``reference.csv``.

Obstacle outlines at an instant come from the config's shape and motion law (geometry, like the workspace
figures); the robot's pose and every plotted curve come from the run's files.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from pfnav.figures.base import FigureContext, FigureSpec, new_figure
from pfnav.registry import lookup, register


def _obstacles(config: dict):
    out = []
    for i, o in enumerate(config.get("obstacles", [])):
        shape = lookup("shape", o["shape"]["type"]).model_validate(o["shape"])
        motion = lookup("motion", o.get("motion", {"type": "static"})["type"]).model_validate(
            o.get("motion", {"type": "static"}))
        out.append((o.get("name") or f"obstacle{i}", shape, motion))
    return out


def _outline(shape, offset) -> np.ndarray:
    """Closed outline ``(k, 2)`` of a shape translated by ``offset`` (a grown shape: its inner obstacle)."""
    if shape.type == "grown":
        return _outline(shape.shape, offset)
    if shape.type == "circle":
        a = np.linspace(0, 2 * np.pi, 60)
        return np.column_stack([shape.center[0] + shape.radius * np.cos(a),
                                shape.center[1] + shape.radius * np.sin(a)]) + offset
    if shape.type == "rectangle":  # by edges, or centre, sides and angle
        corners = shape.corners()
        return np.vstack([corners, corners[:1]]) + offset
    return np.vstack([shape.vertices, shape.vertices[:1]]) + offset


def grown_outline(shape, offset) -> np.ndarray | None:
    """The outline the robot's centre must stay outside of (a grown shape's), or None for a plain shape."""
    if shape.type != "grown":
        return None
    inner = _outline(shape.shape, 0.0)
    if shape.shape.type == "circle":
        centre = np.asarray(shape.shape.center)
        unit = (inner - centre) / shape.shape.radius
        return centre + unit * (shape.shape.radius + shape.by) + offset
    # Minkowski sum with a disc: the inner outline's points pushed out along rounded corners.
    a = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    disc = shape.by * np.column_stack([np.cos(a), np.sin(a)])
    cloud = (inner[:, None, :] + disc[None]).reshape(-1, 2)
    from scipy.spatial import ConvexHull

    hull = cloud[ConvexHull(cloud).vertices]
    return np.vstack([hull, hull[:1]]) + offset


def _triangle(x, y, phi, size) -> np.ndarray:
    body = np.array([[1.0, 0.0], [-0.6, 0.5], [-0.6, -0.5], [1.0, 0.0]]) * size
    c, s = np.cos(phi), np.sin(phi)
    return body @ np.array([[c, s], [-s, c]]) + [x, y]


@register("figure", "smc_trajectory")
class SMCTrajectorySpec(FigureSpec):
    """Robot path in the plane with the robot (triangle) and the obstacles at instants t0..t_{n-1} (Fig 4)."""

    type: Literal["smc_trajectory"] = "smc_trajectory"
    instants: list[float] | None = Field(None, description="times [s]; default: n evenly spaced from the start "
                                         "to the arrival (within the goal tolerance), or over the run")
    n_instants: int = 8
    extent: tuple[float, float, float, float] = (-15.0, 10.0, -10.0, 10.0)
    robot_size: float = 0.5
    security_circles: bool = Field(True, description="dashed security circle R~ of each obstacle per instant")

    def draw(self, ctx: FigureContext):
        series = ctx.timeseries()
        reference = ctx.table("reference.csv") if (ctx.run_dir / "reference.csv").exists() else []
        t = np.asarray(series["t"])
        goal = ctx.config.get("controller", {}).get("goal") or [0.0, 0.0]
        tolerance = ctx.config.get("controller", {}).get("goal_tolerance", 0.0)
        at_goal = np.flatnonzero(np.hypot(np.asarray(series["x"]) - goal[0], np.asarray(series["y"]) - goal[1])
                                 <= tolerance)
        end = t[at_goal[0]] if len(at_goal) else t[-1]
        times = self.instants or list(np.linspace(t[0], end, self.n_instants))
        fig, ax = new_figure(figsize=(9.0, 7.2))
        ax.plot(series["x"], series["y"], color="C0", lw=1.3, label="robot path")
        ax.plot(*goal, "k*", ms=12, label="goal")
        obstacles = _obstacles(ctx.config)
        colours = ["tab:red", "tab:green", "tab:purple", "tab:brown"]
        for j, (name, shape, motion) in enumerate(obstacles):
            track = np.array([shape_ref(shape) + motion.offset(tk) for tk in t])
            ax.plot(track[:, 0], track[:, 1], ":", color=colours[j % 4], lw=0.9, label=f"{name} centre path")
        for k, tk in enumerate(times):
            i = int(np.argmin(np.abs(t - tk)))
            tri = _triangle(series["x"][i], series["y"][i], series["phi"][i], self.robot_size)
            ax.fill(tri[:, 0], tri[:, 1], color="C0", alpha=0.85, zorder=4)
            ax.annotate(f"$t_{k}$", (series["x"][i], series["y"][i]), xytext=(4, 6), textcoords="offset points",
                        fontsize=8, color="C0")
            row = reference[min(i, len(reference) - 1)] if reference else {}
            for j, (name, shape, motion) in enumerate(obstacles):
                offset = motion.offset(t[i])
                poly = _outline(shape, offset)
                ax.fill(poly[:, 0], poly[:, 1], color=colours[j % 4], alpha=0.35 + 0.5 * k / max(1, len(times) - 1),
                        zorder=3)
                grown = grown_outline(shape, offset)
                if grown is not None:
                    ax.plot(grown[:, 0], grown[:, 1], "-", color=colours[j % 4], lw=0.5, zorder=3)
                centre = shape_ref(shape) + offset
                ax.annotate(f"$t_{k}$", centre, xytext=(4, -10), textcoords="offset points", fontsize=7,
                            color=colours[j % 4])
                key = f"radius_{name}"
                if self.security_circles and key in row:
                    a = np.linspace(0, 2 * np.pi, 80)
                    radius = float(row[key])
                    ax.plot(centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a), "--",
                            color=colours[j % 4], lw=0.5, alpha=0.6)
        for j, (name, shape, _) in enumerate(obstacles):
            kind = shape.shape.type if shape.type == "grown" else shape.type
            ax.fill([], [], color=colours[j % 4], alpha=0.6, label=f"{name} ({kind})")
        ax.plot([], [], "--", color="0.4", lw=0.6, label=r"security circle $\tilde R$ at $t_k$")
        if any(shape.type == "grown" for _, shape, _ in obstacles):
            ax.plot([], [], "-", color="0.4", lw=0.5, label="obstacle grown by the robot's footprint")
        ax.set(xlim=self.extent[:2], ylim=self.extent[2:], xlabel="x [m]", ylabel="y [m]", title="Robot trajectory")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        ax.legend(loc="lower right", fontsize=7)
        return fig


def shape_ref(shape) -> np.ndarray:
    from pfnav.control.harmonic_smc import shape_centre

    return shape_centre(shape)


class Curve(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    column: str
    label: str | None = None
    style: str = "-"
    width: float = 1.3


class Panel(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    curves: list[Curve]
    title: str = ""
    ylabel: str = ""
    hlines: dict[str, float] = Field(default_factory=dict, description="label -> level (dotted guide lines)")
    ylim: tuple[float, float] | None = None
    yscale: Literal["linear", "symlog"] = "linear"
    linthresh: float = Field(0.1, description="symlog: linear within +-linthresh, logarithmic beyond")


@register("figure", "table_panels")
class TablePanelsSpec(FigureSpec):
    """Stacked panels of columns of a run's CSV table vs time (harmonic_smc Figs 5-8 from reference.csv)."""

    type: Literal["table_panels"] = "table_panels"
    file: str = "reference.csv"
    panels: list[Panel] = Field(default_factory=lambda: [Panel(curves=[Curve(column="vd")])])
    height: float = 3.0

    def draw(self, ctx: FigureContext):
        rows = ctx.table(self.file)
        data = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
        fig, axes = new_figure(len(self.panels), 1, figsize=(8.0, self.height * len(self.panels)), squeeze=False)
        for ax, panel in zip(axes[:, 0], self.panels, strict=True):
            for curve in panel.curves:
                if curve.column not in data:
                    raise ValueError(f"table_panels: no column {curve.column!r} in {self.file}")
                ax.plot(data["t"], data[curve.column], curve.style, lw=curve.width, label=curve.label or curve.column)
            for label, level in panel.hlines.items():
                ax.axhline(level, color="0.4", ls=":", lw=1.0)
                ax.annotate(label, (data["t"][-1], level), fontsize=8, ha="right", va="bottom", color="0.3")
            if panel.yscale == "symlog":
                ax.set_yscale("symlog", linthresh=panel.linthresh)
                ax.axhspan(-panel.linthresh, panel.linthresh, color="0.9", zorder=0)
            if panel.ylim:
                ax.set_ylim(*panel.ylim)
                self._note_clipped(ax, data, panel)
            ax.set(xlabel="t [s]", ylabel=panel.ylabel, title=panel.title)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, loc="best")
        fig.tight_layout()
        return fig

    @staticmethod
    def _note_clipped(ax, data, panel) -> None:
        """Say how many samples lie beyond the y-limits (e.g. the s_r spikes where R~ switches)."""
        low, high = panel.ylim
        values = np.concatenate([data[c.column] for c in panel.curves])
        outside = (values < low) | (values > high)
        if outside.any():
            text = f"{int(outside.sum())} samples beyond the axis (range {values.min():.3g} .. {values.max():.3g})"
            ax.annotate(text,
                        (0.01, 0.03), xycoords="axes fraction", fontsize=7, color="0.3")


@register("figure", "dipole_gradient_lines")
class DipoleGradientLinesSpec(FigureSpec):
    """Theorem 2: the gradient lines of each case from ``gradient_lines.csv``, with the security circle."""

    type: Literal["dipole_gradient_lines"] = "dipole_gradient_lines"
    columns: int = 3

    def draw(self, ctx: FigureContext):
        from pfnav.output import read_csv

        lines = read_csv(ctx.run_path(None) / "gradient_lines.csv")
        t1 = read_csv(ctx.run_path(None) / "theorem1.csv")
        cases = ctx.config["analysis"]["cases"]
        rows = int(np.ceil(len(cases) / self.columns))
        fig, axes = new_figure(rows, self.columns, figsize=(4.2 * self.columns, 4.0 * rows), squeeze=False)
        for index, (ax, case) in enumerate(zip(axes.ravel(), cases, strict=False)):
            mine = lines["case"] == index
            for k in np.unique(lines["line"][mine]):
                sel = mine & (lines["line"] == k)
                ax.plot(lines["x"][sel], lines["y"][sel], color="C0", lw=0.6)
            inside = t1["case"] == index
            ax.scatter(t1["r"][inside] * np.cos(t1["phi"][inside]), t1["r"][inside] * np.sin(t1["phi"][inside]),
                       s=0.3, c=np.where(t1["E_r"][inside] > 0, 0.0, 1.0), cmap="coolwarm", vmin=0, vmax=1)
            ax.plot(0, 0, "ko", ms=4)
            ax.plot(case["D"], 0, "r*", ms=10)
            beta = case.get("beta")
            ax.set_title(f"{case['name']}: D = {case['D']:g}" + (f", beta = {beta:g}" if beta else ""), fontsize=9)
            span = max(16.0, case["D"] + 2)
            ax.set(xlim=(-span, span), ylim=(-span, span))
            ax.set_aspect("equal")
            ax.grid(alpha=0.3)
        for ax in axes.ravel()[len(cases):]:
            ax.axis("off")
        fig.suptitle("Gradient lines of eq 18 (blue) end at the goal (star); points inside the security circle "
                     "(blue: E_r > 0, red: E_r <= 0)", fontsize=9)
        return fig


@register("figure", "run_animation")
class RunAnimationSpec(FigureSpec):
    """The run as an animation (``pfnav animate``, up to 3 s after the arrival when the run logs one): writes
    ``<id>.gif`` beside the figures; the PNG is a poster of three of its frames (the caption names the GIF)."""

    type: Literal["run_animation"] = "run_animation"
    fps: int = 15
    max_frames: int = 160

    def draw(self, ctx: FigureContext):
        import shutil

        from PIL import Image

        from pfnav.figures.animate import animate_run

        arrival = (ctx.metrics().get("arrival") or {}).get("arrival_time")
        gif = animate_run(ctx.run_dir, ctx.run_dir / "figures" / f"{self.id}.gif", fps=self.fps,
                          max_frames=self.max_frames, until=None if arrival is None else arrival + 3.0)
        paper = ctx.config.get("paper") or ctx.config["name"].split("/")[0]
        shared = ctx.out / paper / "figures" / gif.name  # beside the paper's PNGs (figures.base.paper_figures_dir)
        shared.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(gif, shared)
        fig, axes = new_figure(1, 3, figsize=(13.0, 4.4))
        with Image.open(gif) as image:
            picks = np.linspace(0, image.n_frames - 1, 3).round().astype(int)
            for ax, k in zip(axes, picks, strict=True):
                image.seek(int(k))
                ax.imshow(np.asarray(image.convert("RGB")))
                ax.axis("off")
        fig.suptitle(f"frames of {gif.name} (the animation beside this figure)", fontsize=9)
        fig.tight_layout()
        return fig

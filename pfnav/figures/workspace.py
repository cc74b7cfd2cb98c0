"""Figures in the plane of the task space: obstacles, the steering band's outer boundary Gamma_delta (and,
where the config has an LAC, the edge Gamma' = {V1n = C/2} of the LAC's region), the gripper's path with
its start and target (vector_potential Figs 6-10), optionally the joint torques, and a map of sweep
targets coloured by outcome."""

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


def _lac_bands(config: dict, name: str | None, single: bool) -> list[dict]:
    """The ``band`` blocks of the config's ``harmonic_lac`` terms around obstacle ``name`` (distinct ones)."""
    bands: list[dict] = []
    for term in config.get("controller", {}).get("terms", []):
        band = term.get("band") if isinstance(term, dict) and term.get("type") == "harmonic_lac" else None
        if band and (band.get("obstacle") == name or (band.get("obstacle") is None and single)) and band not in bands:
            bands.append(band)
    return bands


def lac_region_edge(shape, band: dict) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """``(x, y, V1n (ny, nx), C/2)`` for contouring Gamma' = {V1n = C/2}: eq 6's field solved from the
    config's band parameters (geometry, not simulation; the same solve-once cache as the control terms)."""
    from pfnav.control.band import BandSpec
    from pfnav.fields.flowlines import _bbox_of, cached_band_fields

    spec = BandSpec.model_validate(band)
    fields = cached_band_fields((shape.type, shape.model_dump_json()), spec.width, spec.spacing, spec.C,
                                sdf=shape.signed_distance, obstacle_bbox=_bbox_of(shape))
    normal = fields.normal
    return normal.grid.x, normal.grid.y, normal.values.T, 0.5 * fields.C


def _plant(config: dict):
    return lookup("plant", config["plant"]["type"]).model_validate(config["plant"]).build()


def start_position(config: dict) -> np.ndarray | None:
    """The task-space position of the initial state (None if the task space is not the plane)."""
    plant = _plant(config)
    state = np.array([[config.get("initial", {}).get(n, 0.0) for n in plant.state_names]])
    position = plant.task_position(state)[0]
    return position if position.size == 2 else None


def draw_world(ax, config: dict, extent: tuple[float, float, float, float], resolution: int = 500) -> None:
    """Obstacles (filled), each band's outer boundary Gamma_delta (dashed) and, for an LAC's band, Gamma'
    (dotted), on ``ax``."""
    import matplotlib.patches as patches

    shapes = _shapes(config)
    x = np.linspace(extent[0], extent[1], resolution)
    y = np.linspace(extent[2], extent[3], resolution)
    grid = np.stack(np.meshgrid(x, y, indexing="xy"), axis=-1).reshape(-1, 2)
    first = True
    labelled_edge = False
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
        for band in _lac_bands(config, name, len(shapes) == 1):
            gx, gy, v1n, level = lac_region_edge(shape, band)
            ax.contour(gx, gy, v1n, levels=[level], colors="tab:purple", linestyles=":", linewidths=1.1, zorder=2)
            if not labelled_edge:
                ax.plot([], [], ":", color="tab:purple", lw=1.1, label="$\\Gamma'$: $V_{1n} = C/2$ (LAC region edge)")
                labelled_edge = True


def outside_legend(ax) -> None:
    """The legend below the axes, off the obstacle and the path."""
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, fontsize=8, frameon=False)


def _inside(extent, x, y) -> bool:
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    return bool(np.all((x >= extent[0]) & (x <= extent[1]) & (y >= extent[2]) & (y <= extent[3])))


def _shape_box(shape: dict) -> tuple[float, float, float, float] | None:
    """A bounding box of an obstacle shape as written in the config (None if it cannot be told)."""
    if shape.get("type") == "grown":
        inner = _shape_box(shape.get("shape", {}))
        grow = float(shape.get("margin", shape.get("radius", 0.0)) or 0.0)
        return None if inner is None else (inner[0] - grow, inner[1] + grow, inner[2] - grow, inner[3] + grow)
    if "radius" in shape and "center" in shape:
        (cx, cy), r = shape["center"], float(shape["radius"])
        return cx - r, cx + r, cy - r, cy + r
    if all(k in shape for k in ("xmin", "xmax", "ymin", "ymax")):
        return shape["xmin"], shape["xmax"], shape["ymin"], shape["ymax"]
    points = shape.get("vertices") or shape.get("points") or [p for p in (shape.get("a"), shape.get("b")) if p]
    if points:
        xs, ys = zip(*points, strict=True)
        pad = float(shape.get("thickness", 0.0)) / 2
        return min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad
    if "center" in shape:
        cx, cy = shape["center"]
        half = max(float(shape.get("width", 0.0)), float(shape.get("height", 0.0))) / 2
        return cx - half, cx + half, cy - half, cy + half
    return None


def scene_extent(config: dict, x, y, margin: float = 0.1) -> tuple[float, float, float, float]:
    """The box around the path, the target and the obstacles (their start places), widened by ``margin``."""
    xs, ys = list(np.asarray(x, dtype=float)), list(np.asarray(y, dtype=float))
    goal = config.get("controller", {}).get("goal") or []
    if len(goal) == 2:
        xs.append(goal[0])
        ys.append(goal[1])
    for obstacle in config.get("obstacles", []) or []:
        box = _shape_box(obstacle.get("shape", {}) if isinstance(obstacle, dict) else {})
        if box is not None:
            xs += [box[0], box[1]]
            ys += [box[2], box[3]]
    low_x, high_x, low_y, high_y = min(xs), max(xs), min(ys), max(ys)
    pad = margin * max(high_x - low_x, high_y - low_y, 1e-3)
    return low_x - pad, high_x + pad, low_y - pad, high_y + pad


@register("figure", "workspace_path")
class WorkspacePathSpec(FigureSpec):
    """The task-space path with obstacles, band boundary, start and target; optional joint-torque panel."""

    type: Literal["workspace_path"] = "workspace_path"
    x: str = "x"
    y: str = "y"
    extent: tuple[float, float, float, float] | None = Field(
        None, description="xmin, xmax, ymin, ymax; default: the scene's (path, start, target and obstacles, "
                          "with a 10 % margin)")
    torques: bool = Field(False, description="add a panel with the total generalized forces vs time")
    highlight_term: str | None = Field(None, description="overdraw the samples where this term's control is "
                                       "non-zero (from the recorded u_<term>_<control> columns)")
    clearance: bool = Field(False, description="add a panel with the distance to the obstacle vs time, with the "
                            "band's Gamma_delta and (for an LAC's band) Gamma' at the path's place")

    def draw(self, ctx: FigureContext):
        series = ctx.timeseries()
        config = ctx.config
        panels = 1 + self.torques + self.clearance
        if panels > 1:
            fig, axes = new_figure(1, panels, figsize=(8.5 + 4.5 * (panels - 1), 5.4),
                                   gridspec_kw={"width_ratios": [1.5] + [1] * (panels - 1)})
            ax, extra = axes[0], list(axes[1:])
        else:
            fig, ax = new_figure(figsize=(8.5, 5.0))
            extra = []
        if self.clearance:
            draw_clearance(extra.pop(0), config, series, self.x, self.y, self.highlight_term,
                           _plant(config).control_names)
        ax_u = extra.pop(0) if self.torques else None
        extent = self.extent or scene_extent(config, series[self.x], series[self.y])
        draw_world(ax, config, extent)
        # an arm's task position is an output of its joint states: its gripper; a vehicle's is its state
        label = "gripper path" if _plant(config).output_names else "path"
        ax.plot(series[self.x], series[self.y], color="C0", lw=1.4, zorder=3, label=label)
        if self.extent and not _inside(extent, series[self.x], series[self.y]):
            ax.text(0.01, 0.01, "the path leaves the plotted extent", transform=ax.transAxes, color="C3",
                    fontsize=8)
        if self.highlight_term:
            self._highlight(ax, series, _plant(config).control_names)
        ax.plot(series[self.x][0], series[self.y][0], "ko", ms=6, zorder=4, label="start")
        goal = config.get("controller", {}).get("goal") or []
        if len(goal) == 2:
            ax.plot(*goal, "r*", ms=13, zorder=4, label="target")
        ax.set(xlim=extent[:2], ylim=extent[2:], xlabel=f"{self.x} [m]", ylabel=f"{self.y} [m]")
        ax.set_aspect("equal")
        ax.grid(alpha=0.3)
        outside_legend(ax)
        if self.torques:
            for name in _plant(config).control_names:
                ax_u.plot(series["t"], series[f"u_{name}"], label=f"{name} (total)")
            ax_u.axhline(0.0, color="0.5", lw=0.7)
            ax_u.set(xlabel="t [s]", ylabel="joint torque / force", title="joint controls")
            ax_u.grid(alpha=0.3)
            ax_u.legend()
        return fig

    def _highlight(self, ax, series, control_names) -> None:
        columns = [f"u_{self.highlight_term}_{name}" for name in control_names]
        missing = [c for c in columns if c not in series]
        if missing:
            raise ValueError(f"highlight_term {self.highlight_term!r}: no recorded columns {missing}")
        active = np.any([np.asarray(series[c]) != 0.0 for c in columns], axis=0)
        x = np.where(active, np.asarray(series[self.x], dtype=float), np.nan)
        y = np.where(active, np.asarray(series[self.y], dtype=float), np.nan)
        seconds = float(np.sum(np.diff(np.asarray(series["t"], dtype=float))[active[1:]])) if len(active) > 1 else 0.0
        ax.plot(x, y, color="tab:orange", lw=3.0, alpha=0.85, zorder=3.5,
                label=f"{self.highlight_term} acting (u_{self.highlight_term} ≠ 0, {seconds:.2g} s)")


def _any_bands(config: dict) -> list[dict]:
    """The distinct ``band`` blocks of the config's terms."""
    bands: list[dict] = []
    for term in config.get("controller", {}).get("terms", []):
        band = term.get("band") if isinstance(term, dict) else None
        if band and band not in bands:
            bands.append(band)
    return bands


def _gamma_prime_points(shape, band: dict) -> np.ndarray:
    """Points of the contour Gamma' = {V1n = C/2} of ``band`` around ``shape``, ``(K, 2)``."""
    import contourpy

    gx, gy, v1n, level = lac_region_edge(shape, band)
    lines = contourpy.contour_generator(gx, gy, np.nan_to_num(v1n, nan=0.0)).lines(level)
    return np.concatenate([np.asarray(line) for line in lines]) if lines else np.empty((0, 2))


def draw_clearance(ax, config: dict, series, x: str, y: str, highlight: str | None, control_names) -> None:
    """Distance from the path to the (single) obstacle vs time, with the band's outer boundary Gamma_delta
    (its width) and Gamma' (the distance from the obstacle of the Gamma' point nearest the sample: 0.15 m on
    a face of a 0.3 m band, less at a convex corner), so bounces and "pushed out" can be read off."""
    from scipy.spatial import cKDTree

    shapes = _shapes(config)
    if len(shapes) != 1:
        raise ValueError(f"clearance panel: needs exactly one obstacle, the config has {len(shapes)}")
    name, shape = shapes[0]
    t = np.asarray(series["t"], dtype=float)
    path = np.stack([np.asarray(series[x], dtype=float), np.asarray(series[y], dtype=float)], axis=1)
    distance = shape.signed_distance(path)
    ax.plot(t, distance, color="C0", lw=1.3, label="distance to the obstacle")
    if highlight:
        active = np.any([np.asarray(series[f"u_{highlight}_{c}"]) != 0.0 for c in control_names], axis=0)
        ax.plot(t, np.where(active, distance, np.nan), color="tab:orange", lw=3.0, alpha=0.85,
                label=f"{highlight} acting")
    for width in _band_widths(config, name, True):
        ax.axhline(width, color="k", ls="--", lw=0.9, label=f"$\\Gamma_\\delta$ ({width:g} m)")
    bands = _lac_bands(config, name, True) or _any_bands(config)[:1]  # PPC only (Fig 7): the PPC's band
    for band in bands:
        edge = _gamma_prime_points(shape, band)
        if len(edge):
            _, nearest = cKDTree(edge).query(path)
            ax.plot(t, shape.signed_distance(edge[nearest]), color="tab:purple", ls=":", lw=1.3,
                    label="$\\Gamma'$ ($V_{1n} = C/2$) at the path")
    ax.axhline(0.0, color="0.3", lw=0.8)
    top = max(0.35, 1.15 * max(_band_widths(config, name, True) or [0.3]))
    ax.set(xlabel="t [s]", ylabel="distance to the obstacle [m]", ylim=(min(-0.02, float(distance.min())), top),
           title="clearance")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")


@register("figure", "workspace_targets")
class WorkspaceTargetsSpec(FigureSpec):
    """Sweep over targets: each target coloured by outcome (reached / collided / not reached)."""

    type: Literal["workspace_targets"] = "workspace_targets"
    x: str = Field("controller.goal[0]", description="sweep column of the target's x")
    y: str = Field("controller.goal[1]", description="sweep column of the target's y")
    extent: tuple[float, float, float, float] = (-0.5, 6.8, -0.6, 2.6)
    end_points: bool = Field(False, description="also mark where each point that did not reach ended")
    ends_of: str | None = Field(None, description="another sweep's run (same points): mark its end points too")
    end_x: str = Field("final_state.x", description="sweep column of the end point's x")
    end_y: str = Field("final_state.y", description="sweep column of the end point's y")

    def _ends(self, rows) -> np.ndarray:
        ends = [(float(r[self.end_x]), float(r[self.end_y])) for r in rows
                if r.get("status") == "ok" and r.get("reached") != "True"]
        return np.asarray(ends).reshape(-1, 2)

    def draw(self, ctx: FigureContext):
        fig, ax = new_figure(figsize=(8.5, 5.0))
        draw_world(ax, ctx.config, self.extent)
        if self.ends_of is not None:  # drawn first: this run's end points on top show where they coincide
            other = self._ends(ctx.table("sweep.csv", self.ends_of))
            ax.scatter(other[:, 0], other[:, 1], s=60, facecolors="none", edgecolors="tab:blue", zorder=3,
                       label=f"end points of {self.ends_of.split('/')[-1]} ({len(other)})")
        rows = [row for row, _ in ctx.sweep_points()]
        if self.end_points:
            ends = self._ends(rows)
            ax.scatter(ends[:, 0], ends[:, 1], s=18, marker="x", color="tab:red", zorder=4,
                       label=f"end points, not reached ({len(ends)})")
        groups: dict[str, list[tuple[float, float]]] = {k: [] for k in OUTCOME_COLOURS}
        for row in rows:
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
        outside_legend(ax)
        return fig

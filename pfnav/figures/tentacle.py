"""Figures of the tentacle paper, drawn from a ``tentacle_motion`` run's files (never re-simulated).

- ``tentacle_arm_3d`` (Figs 1, 4): the arm shapes of ``shapes.csv`` at several logged times, initial to
  final, in an orthographic 3-D view beside orthographic top (X-Y) and side (Y-Z) views, with the target
  shape, the obstacle point with a sphere (a disc in the views) of the arm's radius D/2 and a wireframe
  (a dotted circle) of d0, the shape at the closest approach, a colour bar of the shapes' times, and a
  panel of the whole arm's distance to the point vs t.
- ``tentacle_phase`` (Figs 2, 5): e'(t) against e(t) from ``arm.csv``.
- ``tentacle_coordinates`` (Figs 3, 6): a. theta_k, q_k; b. their derivatives (``timeseries.csv``);
  c. their accelerations (``accelerations.csv``), on two linear axes: the fast start and the rest.
- ``tentacle_hanging_chain``: the passive hanging arm's oscillation and its fitted frequencies.
- ``tentacle_energy``: a passive swing's kinetic, potential and total energy, and the total's drift.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, PositiveFloat, PositiveInt

from pfnav.figures.base import FigureContext, FigureSpec, MissingInput, measured, new_figure
from pfnav.registry import register


def _columns(table: list[dict], *names: str) -> list[np.ndarray]:
    return [np.array([float(row[n]) for row in table]) for n in names]


def _repulsion(config: dict) -> dict | None:
    for term in config.get("controller", {}).get("terms", []):
        if term.get("type") == "tentacle_repulsion":
            return term
    return None


def _shape_times(t: np.ndarray, tip: np.ndarray, n: int, until: float | None) -> np.ndarray:
    """``n`` logged times in [0, until] at which the tip has covered evenly spaced fractions of its whole
    path length (so that the drawn shapes are spread over the motion, not bunched at its slow end)."""
    end = t[-1] if until is None else min(until, t[-1])
    keep = t <= end
    t, tip = t[keep], tip[keep]
    travelled = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(tip, axis=0), axis=1))])
    if travelled[-1] <= 0:
        return t[:1]
    wanted = travelled[-1] * np.linspace(0.0, 1.0, n)
    return np.unique(t[np.abs(travelled[:, None] - wanted[None, :]).argmin(axis=0)])


@register("figure", "tentacle_arm_3d")
class TentacleArm3DSpec(FigureSpec):
    """The arm in 3-D from the initial to the final shape with intermediate shapes, beside orthographic top
    (X-Y) and side (Y-Z) views (tentacle Figs 1, 4)."""

    type: Literal["tentacle_arm_3d"] = "tentacle_arm_3d"
    shapes: PositiveInt = Field(12, description="how many logged shapes to draw")
    until: PositiveFloat | None = Field(None, description="last intermediate time drawn [s]; default: the end")
    elevation: float = 28.0
    azimuth: float = -140.0

    def draw(self, ctx: FigureContext):
        import matplotlib.pyplot as plt
        from matplotlib.cm import ScalarMappable
        from matplotlib.colors import Normalize

        table = ctx.table("shapes.csv")
        t, x, y, z = _columns(table, "t", "x", "y", "z")
        times = np.unique(t)
        tip_rows = np.flatnonzero(np.r_[t[1:] != t[:-1], True])  # the last joint of every logged time
        chosen = _shape_times(times, np.column_stack([x, y, z])[tip_rows], self.shapes, self.until)
        arm = ctx.table("arm.csv")
        arm_t, distance = _columns(arm, "t", "obstacle_distance")
        obstacle = _obstacle_point(ctx.config)
        with_distance = obstacle is not None and np.all(np.isfinite(distance))
        target = ctx.table("target_shape.csv")
        tx, ty, tz = _columns(target, "x", "y", "z")
        radius = float(ctx.config.get("plant", {}).get("diameter", 0.0)) / 2
        fig = plt.figure(figsize=(16, 8.5) if with_distance else (12.5, 8), layout="constrained")
        grid = fig.add_gridspec(2, 3 if with_distance else 2, width_ratios=[1.6, 1, 1][: 3 if with_distance else 2])
        ax = fig.add_subplot(grid[:, 0], projection="3d")
        views = [fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])]  # top (X-Y), side (Y-Z)
        planes = ((0, 1, "X [m]", "Y [m]", "top view, from +Z (orthographic)"),
                  (1, 2, "Y [m]", "Z [m]", "side view, from +X (orthographic)"))
        ax.set_proj_type("ortho")
        floor = min(z.min(), 0.0) - 0.05  # the shapes' shadows (projections on a horizontal plane)
        last_time = chosen[-1]
        norm = Normalize(0.0, last_time if last_time > 0 else 1.0)
        colours = plt.cm.viridis(norm(chosen))  # the colour bar's mapping

        def draw_shape(points, **style):
            ax.plot(*points.T, **style)
            for view, (i, j, *_rest) in zip(views, planes, strict=True):
                view.plot(points[:, i], points[:, j], **{k: v for k, v in style.items() if k != "label"})

        for k, (tk, colour) in enumerate(zip(chosen, colours, strict=True)):
            rows = t == tk
            label = "initial (t = 0): along OY" if k == 0 else None
            draw_shape(np.column_stack([x[rows], y[rows], z[rows]]), ls="-", marker="o", color=colour, ms=3,
                       lw=1.6 if k else 2.2, label=label)
            ax.plot(x[rows], y[rows], np.full(rows.sum(), floor), "-", color="0.8", lw=0.8)
        last = t == times[-1]
        draw_shape(np.column_stack([x[last], y[last], z[last]]), ls="-", marker="o", color="C3", ms=4, lw=2.4,
                   label=f"final (t = {times[-1]:g} s, the run's end)")
        draw_shape(np.column_stack([tx, ty, tz]), ls="--", color="k", lw=1.2, label="target shape $\\Gamma_T$")
        if obstacle is not None:
            centre, d0 = obstacle
            acting = _repulsion(ctx.config) is not None
            ax.scatter(*centre, color="k", marker="x", s=60,
                       label="obstacle point" if acting else "test 2's obstacle point (no repulsion here)")
            u, v = np.mgrid[0 : 2 * np.pi : 24j, 0 : np.pi : 12j]
            sphere = np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)
            if radius > 0:  # the arm's centreline must stay outside: its surface then clears the point
                ax.plot_surface(*(c + radius * s for c, s in zip(centre, sphere, strict=True)), color="C1",
                                alpha=0.35, lw=0)
            if d0 is not None:
                ax.plot_wireframe(*(c + d0 * s for c, s in zip(centre, sphere, strict=True)), color="0.75", lw=0.3)
            for view, (i, j, *_rest) in zip(views, planes, strict=True):
                view.plot(centre[i], centre[j], "kx", ms=8)
                if radius > 0:
                    view.add_patch(plt.Circle((centre[i], centre[j]), radius, color="C1", alpha=0.35, lw=0))
                if d0 is not None:
                    view.add_patch(plt.Circle((centre[i], centre[j]), d0, fill=False, color="0.6", lw=0.8, ls=":"))
            if with_distance:  # the closest approach: its shape and the shortest segment to the point
                k = int(np.argmin(distance))
                rows = t == arm_t[k]
                shape = np.column_stack([x[rows], y[rows], z[rows]])
                draw_shape(shape, ls="-", color="C1", lw=3.0,
                           label=f"closest approach (t = {arm_t[k]:.3g} s, {1e3 * distance[k]:.1f} mm)")
                near = _closest_on_polyline(shape, centre)
                draw_shape(np.vstack([centre, near]), color="C1", lw=1.0, ls=":")
        ax.set(xlabel="X [m]", ylabel="Y [m]", zlabel="Z [m]")
        lows = np.array([min(x.min(), tx.min()), min(y.min(), ty.min()), floor])
        highs = np.array([max(x.max(), tx.max()), max(y.max(), ty.max()), max(z.max(), tz.max())])
        if obstacle is not None:  # the point and its D/2 disc inside the views
            lows, highs = np.minimum(lows, obstacle[0] - radius), np.maximum(highs, obstacle[0] + radius)
        span = 1.05 * max(highs - lows)  # equal scales on the three axes
        middle = (lows + highs) / 2
        for setter, mid in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), middle, strict=True):
            setter(mid - span / 2, mid + span / 2)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=self.elevation, azim=self.azimuth)
        ax.legend(loc="upper left", fontsize=7)
        note = (f"\norange: the arm's radius D/2 = {1e3 * radius:.0f} mm around the point"
                if obstacle and radius > 0 else "")
        ax.set_title(f"3-D view (orthographic); intermediate shapes at\nt = {', '.join(f'{v:.2g}' for v in chosen)} s"
                     f"{note}", fontsize=8)
        for view, (i, j, xlabel, ylabel, title) in zip(views, planes, strict=True):
            margin = 0.04
            view.set(xlabel=xlabel, ylabel=ylabel, title=title, aspect="equal",
                     xlim=(lows[i] - margin, highs[i] + margin), ylim=(min(lows[j], 0.0) - margin, highs[j] + margin))
            view.axhline(0.0, color="0.85", lw=0.6, zorder=0)
            view.axvline(0.0, color="0.85", lw=0.6, zorder=0)
            view.grid(alpha=0.3)
        bar = fig.colorbar(ScalarMappable(norm=norm, cmap=plt.cm.viridis), ax=ax, orientation="horizontal",
                           shrink=0.6, pad=0.06)
        bar.set_label(f"t [s] of the intermediate shapes (0 to {last_time:.2g} s; final shape in red: "
                      f"t = {times[-1]:g} s)", fontsize=8)
        if with_distance:
            panel = fig.add_subplot(grid[:, 2])
            panel.set_box_aspect(1.4)
            until = self.until if self.until is not None else arm_t[-1]
            shown = arm_t <= until
            panel.plot(arm_t[shown], 1e3 * distance[shown], color="C0", label="arm (centreline) to obstacle point")
            if radius > 0:
                panel.axhline(1e3 * radius, color="C1", lw=1.2, label=f"D/2 = {1e3 * radius:.0f} mm (arm surface)")
            if obstacle[1] is not None:
                panel.axhline(1e3 * obstacle[1], color="0.5", lw=0.8, ls="--", label=f"$d_0$ = {obstacle[1]:g} m")
            k = int(np.argmin(distance))
            panel.plot(arm_t[k], 1e3 * distance[k], "o", color="C1", label=f"closest: {1e3 * distance[k]:.1f} mm")
            panel.set(xlabel="t [s]", ylabel="distance [mm]", title="distance of the whole arm to the obstacle point",
                      ylim=(0, None))
            panel.grid(alpha=0.3)
            panel.legend(fontsize=8, loc="center right")
        return fig


def _obstacle_point(config: dict) -> tuple[np.ndarray, float | None] | None:
    """The obstacle point (and d0) of the run: its repulsion term's, else the analysis's measured point."""
    repulsion = _repulsion(config)
    if repulsion is not None:
        return np.asarray(repulsion["point"], float), float(repulsion["d0"])
    point = (config.get("analysis") or {}).get("obstacle_point")
    return (np.asarray(point, float), None) if point is not None else None


def _closest_on_polyline(joints: np.ndarray, point: np.ndarray) -> np.ndarray:
    start, direction = joints[:-1], np.diff(joints, axis=0)
    fraction = np.clip(np.sum((point - start) * direction, axis=1) / np.sum(direction**2, axis=1), 0.0, 1.0)
    candidates = start + fraction[:, None] * direction
    return candidates[np.argmin(np.linalg.norm(candidates - point, axis=1))]


@register("figure", "tentacle_phase")
class TentaclePhaseSpec(FigureSpec):
    """Phase portrait e'(t) vs e(t) of the whole-arm error (tentacle Figs 2, 5; eqs 32-33)."""

    type: Literal["tentacle_phase"] = "tentacle_phase"

    def draw(self, ctx: FigureContext):
        e, e_dot = _columns(ctx.table("arm.csv"), "e", "e_dot")
        fig, ax = new_figure(figsize=(6.5, 5))
        ax.plot(e, e_dot, color="C0")
        ax.plot(e[0], e_dot[0], "ko", ms=5, label="start")
        ax.plot(e[-1], e_dot[-1], "r*", ms=10, label="end")
        ax.axhline(0, color="0.6", lw=0.7)
        ax.axvline(0, color="0.6", lw=0.7)
        ax.set(xlabel="e(t) [rad m]", ylabel="e'(t) [rad m / s]")
        ax.grid(alpha=0.3)
        ax.legend()
        return fig


@register("figure", "tentacle_coordinates")
class TentacleCoordinatesSpec(FigureSpec):
    """a. generalized coordinates, b. their derivatives, c. their accelerations vs time (tentacle Figs 3, 6)."""

    type: Literal["tentacle_coordinates"] = "tentacle_coordinates"
    until: PositiveFloat | None = Field(None, description="last time shown [s]; default: the end")
    acceleration_split: PositiveFloat = Field(
        0.005, description="panel c on two linear axes: [0, split] (the fast start, from accelerations_start.csv "
        "when present) and [split, until] [s]")

    def draw(self, ctx: FigureContext):
        import matplotlib.pyplot as plt

        series = ctx.timeseries()
        acc = ctx.table("accelerations.csv")
        t = series["t"]
        names = [n for n in series if n.startswith(("theta_", "q_")) and "_dot_" not in n]
        fig = plt.figure(figsize=(9, 11))
        grid = fig.add_gridspec(3, 2)
        t_acc = _columns(acc, "t")[0]
        end = self.until if self.until is not None else t[-1]
        accel = lambda n: _columns(acc, n.replace("_", "_ddot_", 1))[0]  # noqa: E731
        try:  # the start resolved by the analysis's fine second run
            early = ctx.table("accelerations_start.csv")
        except (FileNotFoundError, MissingInput):
            early = acc
        t_start = _columns(early, "t")[0]
        accel_start = lambda n: _columns(early, n.replace("_", "_ddot_", 1))[0]  # noqa: E731
        panels = (
            (grid[0, :], "a. generalized coordinates [rad]", t, lambda n: series[n], 0.0, end),
            (grid[1, :], "b. their derivatives [rad/s]", t, lambda n: series[n.replace("_", "_dot_", 1)], 0.0, end),
            (grid[2, 0], f"c. accelerations [rad/s$^2$], t <= {self.acceleration_split:g} s", t_start, accel_start,
             0.0, self.acceleration_split),
            (grid[2, 1], f"c. (continued) t >= {self.acceleration_split:g} s", t_acc, accel,
             self.acceleration_split, end),
        )
        axes = []
        for cell, title, time, values, start, stop in panels:
            ax = fig.add_subplot(cell)
            shown = (time >= start) & (time <= stop)
            for k, name in enumerate(names):
                style = "-" if name.startswith("theta") else "--"
                colour = f"C{k % (len(names) // 2)}"
                label = name.replace("theta_", "$\\theta_{") .replace("q_", "$q_{") + "}$"
                ax.plot(time[shown], values(name)[shown], style, color=colour, lw=1.3, label=label)
            ax.set(title=title, xlabel="t [s]")
            ax.grid(alpha=0.3)
            axes.append(ax)
        axes[0].legend(ncol=2 if len(names) <= 16 else 4, fontsize=7)
        n = len(names) // 2
        gap = max(float(np.max(np.abs(series[f"theta_{k}"] - series[f"q_{k}"]))) for k in range(1, n + 1))
        if gap < 0.01:  # say so, or the reader looks for the hidden dashed curves
            axes[0].set_title(f"{panels[0][1]}  ($\\theta_k$ and $q_k$ coincide within {gap:.1g} rad)")
        fig.tight_layout()
        return fig


@register("figure", "tentacle_hanging_chain")
class TentacleHangingChainPlotSpec(FigureSpec):
    """The passive hanging arm: its simulated oscillation and the frequencies (tentacle_hanging_chain)."""

    type: Literal["tentacle_hanging_chain"] = "tentacle_hanging_chain"

    def draw(self, ctx: FigureContext):
        t, tip = _columns(ctx.table("deflection.csv"), "t", "tip_angle")
        modes, simulated, continuum, linearised = _columns(
            ctx.table("frequencies.csv"), "mode", "simulated_rad_s", "continuum_rad_s", "linearised_rad_s")
        fig, (top, bottom) = new_figure(2, 1, figsize=(8, 8))
        top.plot(t, 1e3 * tip, lw=1.0)
        top.set(xlabel="t [s]", ylabel="tip rod's angle out of the vertical [mrad]",
                title=f"passive hanging arm, N = {ctx.metrics().get('segments')}: simulated small oscillation")
        top.grid(alpha=0.3)
        width = 0.25
        bottom.bar(modes - width, simulated, width, label="fitted to the simulation")
        bottom.bar(modes, linearised, width, label="N-rod linearisation eig(C$^{-1}$K)")
        bottom.bar(modes + width, continuum, width, label="hanging chain $(j_{0,n}/2)\\sqrt{g/L}$")
        for m, value, lin, cont in zip(modes, simulated, linearised, continuum, strict=True):
            bottom.text(m - width, value, f"{value:.4f}\n{value / lin - 1:+.1e} lin\n{value / cont - 1:+.1e} cont",
                        ha="center", va="bottom", fontsize=7)
        bottom.set(xlabel="mode n", ylabel="angular frequency [rad/s]", xticks=modes,
                   ylim=(0, 1.3 * max(simulated.max(), continuum.max())))
        bottom.legend(fontsize=8, loc="upper left")
        bottom.grid(alpha=0.3, axis="y")
        fig.tight_layout()
        return fig


@register("figure", "tentacle_energy")
class TentacleEnergyPlotSpec(FigureSpec):
    """A passive swing: kinetic, potential and total energy and the total's relative drift (tentacle_passive_energy)."""

    type: Literal["tentacle_energy"] = "tentacle_energy"

    def draw(self, ctx: FigureContext):
        t, kinetic, potential, total = _columns(ctx.table("energy.csv"), "t", "kinetic", "potential", "total")
        metrics = ctx.metrics()
        available = metrics["energy_available_j"]
        fig, (top, bottom) = new_figure(2, 1, figsize=(8, 7.5))
        for values, label in ((kinetic, "kinetic"), (potential - potential.min(), "potential (minus its minimum)"),
                              (total - potential.min(), "total (same offset)")):
            top.plot(t, 1e3 * values, label=label)
        top.set(xlabel="t [s]", ylabel="energy [mJ]",
                title=f"passive swing, N = {metrics.get('segments')} (angles move by up to "
                      f"{measured(metrics['max_angle_swing_rad'])} rad)")
        top.legend(fontsize=8)
        top.grid(alpha=0.3)
        bottom.semilogy(t, np.maximum(np.abs(total - total[0]) / available, 1e-17), color="C2")
        bottom.axhline(1e-6, color="C3", ls="--", lw=0.8, label="claimed bound $10^{-6}$")
        bottom.set(xlabel="t [s]", ylabel="|E(t) - E(0)| / (E(0) - E$_{hanging}$)",
                   title=f"relative energy drift: max {measured(metrics['energy_relative_drift'])}")
        bottom.legend(fontsize=8)
        bottom.grid(alpha=0.3)
        fig.tight_layout()
        return fig


@register("figure", "tentacle_convergence")
class TentacleConvergencePlotSpec(FigureSpec):
    """Change of the tip path and of e(t) per doubling of N, log-log, with an N^-2 guide (tentacle_convergence)."""

    type: Literal["tentacle_convergence"] = "tentacle_convergence"

    def draw(self, ctx: FigureContext):
        n_to, tip, e = _columns(ctx.table("convergence.csv"), "n_to", "max_tip_change", "max_e_change")
        fig, ax = new_figure(figsize=(6.5, 4.5))
        ax.loglog(n_to, tip, "o-", label="max over t of |tip(N) - tip(N/2)| [m]")
        ax.loglog(n_to, e, "s-", label="max over t of |e(N) - e(N/2)| [rad m]")
        ax.loglog(n_to, tip[0] * (n_to / n_to[0]) ** -2.0, "k:", label="$\\propto N^{-2}$")
        ax.set(xlabel="N (segments)", ylabel="change per doubling of N")
        ax.set_xticks(n_to, [f"{int(v)}" for v in n_to])
        ax.set_xticks([], minor=True)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
        return fig


@register("figure", "tentacle_sweep")
class TentacleSweepPlotSpec(FigureSpec):
    """Test 2 over obstacle placements x N or eta (a test2_sweep or test2_eta run): the whole arm's closest
    approach and its final distance from the target shape, per point (sweep.csv)."""

    type: Literal["tentacle_sweep"] = "tentacle_sweep"

    def draw(self, ctx: FigureContext):
        rows = ctx.table("sweep.csv")
        keys = sorted(k for k in rows[0] if ".point[" in k)  # the swept coordinates of the obstacle point
        for row in rows:
            row["placement"] = "(" + ", ".join(f"{float(row[k]):g}" for k in keys) + ")"
        # the series: the other swept parameter (N, or the repulsion's eta), else the config's N
        series_key = next((k for k in ("plant.segments", "controller.terms[2].eta") if k in rows[0]), None)
        label = {"plant.segments": "N = {:g}", "controller.terms[2].eta": "$\\eta$ = {:g}"}.get(series_key, "N = {:g}")
        for row in rows:
            row["series"] = float(row[series_key]) if series_key else float(ctx.config["plant"]["segments"])
        placements = list(dict.fromkeys(row["placement"] for row in rows))
        series = sorted({row["series"] for row in rows})
        radius = float(ctx.config.get("plant", {}).get("diameter", 0.0)) / 2
        fig, (top, bottom) = new_figure(2, 1, figsize=(9, 7.5))
        width = 0.8 / len(series)
        for k, value in enumerate(series):
            mine = [next(r for r in rows if r["placement"] == p and r["series"] == value) for p in placements]
            x = np.arange(len(placements)) + (k - (len(series) - 1) / 2) * width
            name = label.format(value)
            top.bar(x, [1e3 * float(r["arm.obstacle_min_distance"]) for r in mine], width, label=name)
            bottom.bar(x, [1e3 * float(r["arm.final_max_joint_to_target"]) for r in mine], width, label=name)
        top.axhline(1e3 * radius, color="C3", lw=1.2, label=f"D/2 = {1e3 * radius:.0f} mm")
        top.set(ylabel="closest approach of the arm [mm]", title="whole arm to the obstacle point, per placement")
        top.set_ylim(0, 1.3 * max(1e3 * float(r["arm.obstacle_min_distance"]) for r in rows))  # room for the legend
        bottom.axhline(0.1, color="C3", lw=1.2, ls="--", label="0.1 mm (test 1's threshold)")
        bottom.set_yscale("log")
        bottom.set(ylabel="final max |joint - $\\Gamma_T$| [mm]", title="final distance from the target shape")
        labels = placements
        for ax in (top, bottom):
            ax.set_xticks(np.arange(len(placements)), labels, fontsize=7)
            ax.grid(alpha=0.3, axis="y")
            ax.legend(fontsize=7, ncol=3)
        bottom.set_xlabel("obstacle point (xR, yR, zR) [m]")
        fig.tight_layout()
        return fig

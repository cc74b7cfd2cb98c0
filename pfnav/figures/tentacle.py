"""Figures of the tentacle paper, drawn from a ``tentacle_motion`` run's files (never re-simulated).

- ``tentacle_arm_3d`` (Figs 1, 4): the arm shapes of ``shapes.csv`` at several logged times, initial to
  final, with the target shape and the obstacle point (and its d0 sphere) of the run's repulsion term.
- ``tentacle_phase`` (Figs 2, 5): e'(t) against e(t) from ``arm.csv``.
- ``tentacle_coordinates`` (Figs 3, 6): a. theta_k, q_k; b. their derivatives (``timeseries.csv``);
  c. their accelerations (``accelerations.csv``).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field, PositiveFloat, PositiveInt

from pfnav.figures.base import FigureContext, FigureSpec, new_figure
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
    """The arm in 3-D from the initial to the final shape with intermediate shapes (tentacle Figs 1, 4)."""

    type: Literal["tentacle_arm_3d"] = "tentacle_arm_3d"
    shapes: PositiveInt = Field(12, description="how many logged shapes to draw")
    until: PositiveFloat | None = Field(None, description="last intermediate time drawn [s]; default: the end")
    elevation: float = 28.0
    azimuth: float = -140.0

    def draw(self, ctx: FigureContext):
        import matplotlib.pyplot as plt

        table = ctx.table("shapes.csv")
        t, x, y, z = _columns(table, "t", "x", "y", "z")
        times = np.unique(t)
        tip_rows = np.flatnonzero(np.r_[t[1:] != t[:-1], True])  # the last joint of every logged time
        chosen = _shape_times(times, np.column_stack([x, y, z])[tip_rows], self.shapes, self.until)
        fig = plt.figure(figsize=(7.5, 6.5))
        ax = fig.add_subplot(projection="3d")
        ax.set_proj_type("ortho")
        floor = min(z.min(), 0.0) - 0.05  # the shapes' shadows (projections on a horizontal plane)
        colours = plt.cm.viridis(np.linspace(0.0, 0.9, len(chosen)))
        for k, (tk, colour) in enumerate(zip(chosen, colours, strict=True)):
            rows = t == tk
            label = "initial (t = 0)" if k == 0 else None
            ax.plot(x[rows], y[rows], z[rows], "-o", color=colour, ms=3, lw=1.6 if k else 2.2, label=label)
            ax.plot(x[rows], y[rows], np.full(rows.sum(), floor), "-", color="0.8", lw=0.8)
        last = t == times[-1]
        ax.plot(x[last], y[last], z[last], "-o", color="C3", ms=4, lw=2.4, label=f"final (t = {times[-1]:g} s)")
        target = ctx.table("target_shape.csv")
        tx, ty, tz = _columns(target, "x", "y", "z")
        ax.plot(tx, ty, tz, "k--", lw=1.2, label="target shape $\\Gamma_T$")
        repulsion = _repulsion(ctx.config)
        if repulsion is not None:
            centre, d0 = np.asarray(repulsion["point"], float), float(repulsion["d0"])
            ax.scatter(*centre, color="k", marker="x", s=60, label=f"obstacle point, $d_0$ = {d0:g} m")
            u, v = np.mgrid[0 : 2 * np.pi : 24j, 0 : np.pi : 12j]
            ax.plot_wireframe(centre[0] + d0 * np.cos(u) * np.sin(v), centre[1] + d0 * np.sin(u) * np.sin(v),
                              centre[2] + d0 * np.cos(v), color="0.6", lw=0.4)
        ax.set(xlabel="X [m]", ylabel="Y [m]", zlabel="Z [m]")
        lows = [min(x.min(), tx.min()), min(y.min(), ty.min()), floor]
        highs = [max(x.max(), tx.max()), max(y.max(), ty.max()), max(z.max(), tz.max())]
        span = 1.05 * max(hi - lo for lo, hi in zip(lows, highs, strict=True))  # equal scales on the three axes
        for setter, lo, hi in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), lows, highs, strict=True):
            mid = (lo + hi) / 2
            setter(mid - span / 2, mid + span / 2)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=self.elevation, azim=self.azimuth)
        ax.legend(loc="upper left", fontsize=8)
        ax.set_title(f"shapes at t = {', '.join(f'{v:.2g}' for v in chosen)} s", fontsize=8)
        return fig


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
    acceleration_until: PositiveFloat | None = Field(None, description="last time of panel c [s]")
    acceleration_linthresh: PositiveFloat | None = Field(
        1.0, description="panel c on a symlog scale, linear below this [rad/s^2] (None: linear scale)")

    def draw(self, ctx: FigureContext):
        series = ctx.timeseries()
        acc = ctx.table("accelerations.csv")
        t = series["t"]
        names = [n for n in series if n.startswith(("theta_", "q_")) and "_dot_" not in n]
        fig, axes = new_figure(3, 1, figsize=(8, 10))
        t_acc = _columns(acc, "t")[0]
        panels = (
            ("a. generalized coordinates [rad]", t, lambda n: series[n], self.until),
            ("b. their derivatives [rad/s]", t, lambda n: series[n.replace("_", "_dot_", 1)], self.until),
            ("c. accelerations [rad/s$^2$]", t_acc,
             lambda n: _columns(acc, n.replace("_", "_ddot_", 1))[0], self.acceleration_until or self.until),
        )
        for ax, (title, time, values, until) in zip(axes, panels, strict=True):
            shown = time <= (until if until is not None else time[-1])
            for k, name in enumerate(names):
                style = "-" if name.startswith("theta") else "--"
                colour = f"C{k % (len(names) // 2)}"
                label = name.replace("theta_", "$\\theta_{") .replace("q_", "$q_{") + "}$"
                ax.plot(time[shown], values(name)[shown], style, color=colour, lw=1.3, label=label)
            ax.set(title=title, xlabel="t [s]")
            ax.grid(alpha=0.3)
        if self.acceleration_linthresh is not None:  # the start's spike (~1e4) and the slow tail (~1) both show
            axes[2].set_yscale("symlog", linthresh=self.acceleration_linthresh)
        axes[0].legend(ncol=2, fontsize=8)
        n = len(names) // 2
        gap = max(float(np.max(np.abs(series[f"theta_{k}"] - series[f"q_{k}"]))) for k in range(1, n + 1))
        if gap < 0.01:  # say so, or the reader looks for the hidden dashed curves
            axes[0].set_title(f"{panels[0][0]}  ($\\theta_k$ and $q_k$ coincide within {gap:.1g} rad)")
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

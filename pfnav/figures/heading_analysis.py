"""Figures of the heading analyses of attractor_dynamics: Fig 1 (eqs 30/31), Figs 3-5 (bifurcation
diagrams), Fig 6 (phase spaces). They read the analysis CSVs of their run, never recompute."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from pfnav.figures.base import FigureContext, FigureSpec, MissingInput, new_figure
from pfnav.registry import register

ATTRACTOR = {"marker": "o", "color": "tab:green", "label": "attractor"}
REPELLER = {"marker": "x", "color": "tab:red", "label": "repeller"}


class _Source:
    """Where an analysis figure reads its tables: the run itself, or, for a sweep over the analysis, its
    first successful point (runs/<i>/, with that point's sweep.csv row as metrics)."""

    def __init__(self, ctx: FigureContext, needs: str):
        self.ctx, self.label, self.row = ctx, "", None
        self.folder = ctx.run_dir
        if (ctx.run_dir / needs).exists() or not (ctx.run_dir / "sweep.csv").exists():
            return
        rows = ctx.table("sweep.csv")
        for row in rows:
            folder = ctx.run_dir / "runs" / row["index"]
            if row.get("status") == "ok" and (folder / needs).exists():
                self.folder, self.row = folder, row
                self.label = f" (sweep point {row['index']} of {len(rows)})"
                return
        raise MissingInput(f"no sweep point of {ctx.run_dir} kept its {needs} (save_timeseries)")

    def table(self, filename: str) -> list[dict]:
        import csv

        path = self.folder / filename
        if not path.exists():
            raise MissingInput(f"{path} is missing")
        with open(path, newline="") as handle:
            return list(csv.DictReader(handle))

    def value(self, key: str):
        """A metric (dotted path) of this run or this sweep point; None if absent."""
        if self.row is not None:
            text = self.row.get(key, "")
            return float(text) if text not in ("", "None") else None
        node = self.ctx.metrics()
        for part in key.split("."):
            node = node.get(part) if isinstance(node, dict) else None
        return node


def _column(rows: list[dict], name: str) -> np.ndarray:
    return np.array([float(r[name]) for r in rows])


def _fixed_point_marks(ax, rows: list[dict], size: float = 40) -> None:
    """Fixed points on the phi axis (f = 0): attractors green discs, repellers red crosses; a jump of f
    (infinite slope) as a hollow square."""
    for style in (ATTRACTOR, REPELLER):
        sel = [r for r in rows if r["kind"] == style["label"]]
        if not sel:
            continue
        phi = np.rad2deg(_column(sel, "phi"))
        jump = ~np.isfinite(_column(sel, "slope"))
        if (~jump).any():
            ax.scatter(phi[~jump], 0 * phi[~jump], s=size, marker=style["marker"], color=style["color"],
                       label=style["label"], zorder=3)
        if jump.any():
            ax.scatter(phi[jump], 0 * phi[jump], s=size, marker="s", facecolors="none", edgecolors=style["color"],
                       label=f"{style['label']} (jump of f)", zorder=3)


@register("figure", "bifurcation_diagram")
class BifurcationDiagramSpec(FigureSpec):
    """Fixed points phi* vs distance to the obstacle from bifurcation.csv (attractor_dynamics Figs 3-5).

    Zeros of f are drawn as points (attractors green, repellers red). A jump of f (eq 30 at psi_F + pi) is
    not a fixed point in the paper's sense: it is drawn as a thin dashed grey line, labelled as such. The
    dotted guides are the measured transitions (metrics ``thresholds``), never typed-in distances."""

    type: Literal["bifurcation_diagram"] = "bifurcation_diagram"

    def draw(self, ctx: FigureContext):
        source = _Source(ctx, "bifurcation.csv")
        rows = source.table("bifurcation.csv")
        fig, ax = new_figure(figsize=(7.5, 4.5))
        jumps = [r for r in rows if not np.isfinite(float(r["slope"]))]
        if jumps:
            d, phi = _column(jumps, "d"), np.rad2deg(_column(jumps, "phi"))
            order = np.argsort(d)
            d, phi = d[order], phi[order]
            phi = np.where(np.abs(np.diff(phi, prepend=phi[0])) > 90, np.nan, phi)  # break where the jump moves
            ax.plot(d, phi, color="0.55", ls="--", lw=0.8, label="jump of f (sign change, not a fixed point)")
        for style in (ATTRACTOR, REPELLER):
            sel = [r for r in rows if r["kind"] == style["label"] and np.isfinite(float(r["slope"]))]
            if sel:
                ax.scatter(_column(sel, "d"), np.rad2deg(_column(sel, "phi")), s=3, color=style["color"],
                           label=style["label"])
        marks = sorted({v for v in (source.value("thresholds.upper"), source.value("thresholds.lower"))
                        if v is not None})
        for k, d in enumerate(marks):
            ax.axvline(d, color="0.4", ls=":", lw=1, label="measured transitions" if k == 0 else None)
            ax.annotate(f"{d * 100:.1f} cm", (d, 170), xytext=(3, 0), textcoords="offset points", fontsize=8)
        law = ctx.config["analysis"]["heading"]["law"]
        ax.set(xlabel="distance to the obstacle d [m]", ylabel="fixed point phi* [deg]", ylim=(-185, 185),
               yticks=range(-180, 181, 45), title=f"{law}: fixed points of phi' = f(phi){source.label}")
        ax.grid(alpha=0.3)
        ax.legend(markerscale=4, loc="lower right", fontsize=8)
        return fig


@register("figure", "phase_spaces")
class PhaseSpacesSpec(FigureSpec):
    """f(phi) at several distances: target (green), obstacle (red), total (black) (attractor_dynamics Fig 6)."""

    type: Literal["phase_spaces"] = "phase_spaces"

    def draw(self, ctx: FigureContext):
        source = _Source(ctx, "phase_portraits.csv")
        curves = source.table("phase_portraits.csv")
        points = source.table("fixed_points.csv")
        d = _column(curves, "d")
        distances = list(dict.fromkeys(d))
        fig, axes = new_figure(len(distances), 1, figsize=(7, 2.2 * len(distances)), sharex=True)
        for ax, dv in zip(np.atleast_1d(axes), distances, strict=True):
            sel = [r for r, x in zip(curves, d, strict=True) if x == dv]
            phi = np.rad2deg(_column(sel, "phi"))
            ax.plot(phi, _column(sel, "target"), color="green", lw=1.2, label="target")
            ax.plot(phi, _column(sel, "obstacle"), color="red", lw=1.2, label="obstacle")
            ax.plot(phi, _column(sel, "total"), color="black", lw=1.8, label="total")
            ax.axhline(0.0, color="0.6", lw=0.6)
            here = [r for r in points if float(r["d"]) == dv]
            for style in (ATTRACTOR, REPELLER):
                xs = np.rad2deg([float(r["phi"]) for r in here if r["kind"] == style["label"]])
                ax.scatter(xs, np.zeros_like(xs), marker=style["marker"], color=style["color"], zorder=3, s=30)
            ax.set_ylabel("dphi/dt [1/s]")
            ax.set_title(f"d = {dv:g} m", fontsize=9, loc="left")
            ax.grid(alpha=0.3)
        last = np.atleast_1d(axes)[-1]
        last.set(xlabel="heading phi [deg] (obstacle and target at 0)", xticks=range(-180, 181, 45))
        np.atleast_1d(axes)[0].legend(loc="upper right", fontsize=8, ncol=3)
        return fig


@register("figure", "pfm_phase_plots")
class PFMPhasePlotsFigureSpec(FigureSpec):
    """Phase plots of eq 30 (top) and eq 31 (bottom) around psi_F (attractor_dynamics Fig 1)."""

    type: Literal["pfm_phase_plots"] = "pfm_phase_plots"

    def draw(self, ctx: FigureContext):
        source = _Source(ctx, "phase_plots.csv")
        table = source.table("phase_plots.csv")
        psi_f = source.value("analysis.psi_f") if source.row and "analysis.psi_f" in source.row else None
        psi_f = float(ctx.config["analysis"]["psi_f"]) if psi_f is None else psi_f
        phi = np.rad2deg(_column(table, "phi") - psi_f)
        fig, axes = new_figure(2, 1, figsize=(6.5, 6), sharex=True)
        for ax, name, title in ((axes[0], "eq30", "Eq 30: h = -k (phi - psi_F)"),
                                (axes[1], "eq31", "Eq 31: h = -k sin(phi - psi_F)")):
            ax.plot(phi, _column(table, name), color="black")
            ax.axhline(0.0, color="0.6", lw=0.6)
            rows = source.table(f"fixed_points_{name}.csv")
            for r in rows:  # shown relative to psi_F, on the plotted turn (-180, 180]
                r["phi"] = str(np.pi - np.mod(np.pi - (float(r["phi"]) - psi_f), 2 * np.pi))
            _fixed_point_marks(ax, rows, size=60)
            ax.set(ylabel="dphi/dt", title=title)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, loc="upper right")
        axes[1].set(xlabel="phi - psi_F [deg]", xticks=range(-180, 181, 45))
        return fig


@register("figure", "threshold_sweep")
class ThresholdSweepSpec(FigureSpec):
    """Measured transition distances over a robustness sweep of the Fig-5 analysis (sweep.csv), with the
    paper's distances and their precision as bands; filled markers where the three regimes appear."""

    type: Literal["threshold_sweep"] = "threshold_sweep"
    parameter: str = Field(description="sweep.csv column on the x axis")
    series: str | None = Field(None, description="sweep.csv column that splits the points into lines")
    upper: float = 0.65  # m, the paper's distances and their precision (multiples of 5 cm)
    lower: float = 0.20
    tolerance: float = 0.025

    def draw(self, ctx: FigureContext):
        rows = [r for r in ctx.table("sweep.csv") if r["status"] == "ok"]
        fig, ax = new_figure(figsize=(7, 4.2))
        for value, label in ((self.upper, "paper: 65 cm"), (self.lower, "paper: 20 cm")):
            ax.axhspan(value - self.tolerance, value + self.tolerance, color="0.85", lw=0)
            ax.axhline(value, color="0.5", lw=0.8, ls="--")
            ax.annotate(label, (0.01, value + self.tolerance), xycoords=("axes fraction", "data"), fontsize=8,
                        va="bottom", color="0.35")
        groups = sorted({r[self.series] for r in rows}) if self.series else [None]
        for group, color in zip(groups, ("tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:red"),
                                strict=False):
            sel = [r for r in rows if self.series is None or r[self.series] == group]
            sel.sort(key=lambda r: float(r[self.parameter]))
            x = np.array([float(r[self.parameter]) for r in sel])
            ok = np.array([r.get("regimes.paper_picture") == "True" for r in sel])
            name = "" if group is None else f"{self.series.split('.')[-1]} = {group}: "
            for key, marker in (("thresholds.upper", "^"), ("thresholds.lower", "v")):
                y = np.array([float(r[key]) if r.get(key) not in ("", "None", None) else np.nan for r in sel])
                ax.plot(x, y, color=color, lw=0.8)
                ax.scatter(x[ok], y[ok], marker=marker, color=color, s=36,
                           label=f"{name}{key.split('.')[-1]} transition (three regimes)")
                ax.scatter(x[~ok], y[~ok], marker=marker, facecolors="none", edgecolors=color, s=36,
                           label=f"{name}{key.split('.')[-1]} transition (not the paper's regimes)"
                           if (~ok).any() else None)
        ax.set(xlabel=self.parameter.split(".")[-1], ylabel="measured transition distance [m]", ylim=(0, None))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2)
        return fig

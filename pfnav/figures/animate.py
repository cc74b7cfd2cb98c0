"""Animate a planar-vehicle run (``pfnav animate RUN_DIR``): the robot as a triangle moving along its path,
the obstacles moving by their motion laws, each obstacle's security circle with its logged radius R~.

Reads only the run's files: ``config.yaml`` (obstacle shapes and motion laws, goal), ``timeseries.csv``
(x, y, phi) and, when present, ``reference.csv`` (the harmonic_smc analysis: ``radius_<obstacle>``). Writes
a GIF with matplotlib's PillowWriter (pillow comes with matplotlib), or an MP4 through ffmpeg when the
output name ends in .mp4.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml

from pfnav.output import read_csv


class AnimationError(Exception):
    """A run directory that cannot be animated (a clear one-line reason)."""


def _load(run_dir: Path) -> tuple[dict, dict, dict | None]:
    config_path, series_path = run_dir / "config.yaml", run_dir / "timeseries.csv"
    if not config_path.exists():
        raise AnimationError(f"{run_dir}: no config.yaml here (is it a run directory, e.g. "
                             "results/harmonic_smc/scenario?)")
    if not series_path.exists():
        sweep = " (a sweep: animate one of its points, runs/<i>/, saved with save_timeseries)" if (
            run_dir / "sweep.csv").exists() else ""
        raise AnimationError(f"{run_dir}: no timeseries.csv{sweep}")
    config = yaml.safe_load(config_path.read_text())
    series = read_csv(series_path)
    missing = [c for c in ("t", "x", "y", "phi") if c not in series]
    if missing:
        raise AnimationError(f"{series_path}: no column(s) {missing}; animate needs a planar vehicle (x, y, phi)")
    reference = read_csv(run_dir / "reference.csv") if (run_dir / "reference.csv").exists() else None
    return config, series, reference


def frame_indices(n_samples: int, max_frames: int) -> np.ndarray:
    """At most ``max_frames`` evenly spaced sample indices, first and last included."""
    return np.unique(np.linspace(0, n_samples - 1, min(n_samples, max_frames)).round().astype(int))


def animate_run(run_dir: str | Path, output: str | Path | None = None, fps: int = 15, max_frames: int = 240,
                extent: tuple[float, float, float, float] | None = None, until: float | None = None) -> Path:
    """Write the animation of ``run_dir`` to ``output`` (default RUN_DIR/figures/animation.gif), up to time
    ``until`` (default: the whole run); returns the path."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib import animation

    from pfnav.figures.harmonic_smc import _obstacles, _outline, _triangle, grown_outline, shape_ref

    if fps < 1:
        raise AnimationError(f"--fps: expected at least 1 frame per second, got {fps}")
    if max_frames < 1:
        raise AnimationError(f"--max-frames: expected at least 1 frame, got {max_frames}")
    run_dir = Path(run_dir)
    config, series, reference = _load(run_dir)
    output = Path(output) if output else run_dir / "figures" / "animation.gif"
    if output.suffix not in (".gif", ".mp4"):
        raise AnimationError(f"{output}: the output must end in .gif or .mp4")
    if output.suffix == ".mp4" and not animation.FFMpegWriter.isAvailable():
        raise AnimationError("no ffmpeg on PATH for an .mp4: write a .gif instead")
    t, x, y, phi = (np.asarray(series[c], dtype=float) for c in ("t", "x", "y", "phi"))
    if until is not None and not (np.isfinite(until) and until >= t[0]):
        raise AnimationError(f"--until: expected a time from the run's start t = {t[0]:g} s on, got {until}")
    obstacles = _obstacles(config)
    goal = (config.get("controller") or {}).get("goal") or [0.0, 0.0]
    if extent is None:  # the run's trajectory figure's, else the robot's and the obstacles' paths
        extents = [f["extent"] for f in config.get("figures") or [] if f.get("extent")]
        if extents:
            extent = tuple(extents[0])
        else:
            tracks = [np.array([shape_ref(shape) + motion.offset(tk) for tk in t[:: max(1, len(t) // 50)]])
                      for _, shape, motion in obstacles]
            xs = np.concatenate([x, [goal[0]], *[tr[:, 0] for tr in tracks]])
            ys = np.concatenate([y, [goal[1]], *[tr[:, 1] for tr in tracks]])
            extent = (xs.min() - 2.0, xs.max() + 2.0, ys.min() - 2.0, ys.max() + 2.0)
    colours = ["tab:red", "tab:green", "tab:purple", "tab:brown"]
    fig, ax = plt.subplots(figsize=(7.0, 7.0 * (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-9) + 0.6))
    ax.set(xlim=extent[:2], ylim=extent[2:], xlabel="x [m]", ylabel="y [m]")
    ax.set_aspect("equal")
    ax.grid(alpha=0.3)
    ax.plot(*goal, "k*", ms=12)
    trail, = ax.plot([], [], color="C0", lw=1.2)
    robot = ax.fill([], [], color="C0", zorder=5)[0]
    bodies, rims, circles = [], [], []
    for j, (name, _shape, _motion) in enumerate(obstacles):
        colour = colours[j % 4]
        bodies.append(ax.fill([], [], color=colour, alpha=0.7, zorder=4, label=name)[0])
        rims.append(ax.plot([], [], "-", color=colour, lw=0.6)[0])
        circles.append(ax.plot([], [], "--", color=colour, lw=0.8)[0])
    title = ax.set_title("")
    if obstacles:  # the legend names them (matplotlib warns on an empty one)
        ax.legend(loc="lower right", fontsize=8)
    size = 0.5
    angles = np.linspace(0, 2 * np.pi, 90)

    def draw(k: int):
        trail.set_data(x[: k + 1], y[: k + 1])
        robot.set_xy(_triangle(x[k], y[k], phi[k], size))
        for j, (name, shape, motion) in enumerate(obstacles):
            offset = motion.offset(t[k])
            bodies[j].set_xy(_outline(shape, offset))
            grown = grown_outline(shape, offset)
            rims[j].set_data(*(grown.T if grown is not None else ([], [])))
            key = f"radius_{name}"
            if reference is not None and key in reference:
                centre = shape_ref(shape) + offset
                radius = float(reference[key][min(k, len(reference[key]) - 1)])
                circles[j].set_data(centre[0] + radius * np.cos(angles), centre[1] + radius * np.sin(angles))
        title.set_text(f"t = {t[k]:5.1f} s")
        return [trail, robot, *bodies, *rims, *circles, title]

    last = len(t) if until is None else max(1, int(np.searchsorted(t, until, side="right")))
    frames = frame_indices(last, max_frames)
    movie = animation.FuncAnimation(fig, draw, frames=frames, blit=False)
    output.parent.mkdir(parents=True, exist_ok=True)
    writer = animation.PillowWriter(fps=fps) if output.suffix == ".gif" else animation.FFMpegWriter(fps=fps)
    movie.save(output, writer=writer)
    plt.close(fig)
    return output

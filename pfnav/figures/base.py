"""The figure contract: a spec with ``id`` and the paper's ``caption`` that draws from result files.

Figures are written to ``<run dir>/figures/<id>.png`` and copied to ``<out>/<paper>/figures/<id>.png``.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import sys
from pathlib import Path

import yaml
from pydantic import field_validator

from pfnav.output import read_csv
from pfnav.registry import ComponentSpec
from pfnav.spec.errors import SpecError
from pfnav.spec.names import run_name_problem


class MissingInput(Exception):
    """A figure's input (another run's results) is not there yet."""


class FigureSpec(ComponentSpec):
    """Base of figure specs."""

    id: str
    caption: str = ""
    title: str | None = None

    @field_validator("id")
    @classmethod
    def _file_name(cls, id: str) -> str:
        """The id names the PNG file, so it is one safe path segment."""
        problem = run_name_problem(id) or ("expected one segment, without /" if "/" in id else None)
        if problem:
            raise ValueError(f"a figure id names its PNG file: {problem}")
        return id

    def draw(self, ctx: FigureContext):  # pragma: no cover - abstract
        raise NotImplementedError

    def columns_read(self) -> set[str]:
        """Columns of the run's own timeseries.csv this figure draws (checked against the plant's at
        validation); empty for figures that read other files."""
        return set()


class FigureContext:
    """Read access to a run directory and to other runs under the same output root."""

    def __init__(self, run_dir: Path, out: Path):
        self.run_dir = Path(run_dir)
        self.out = Path(out)
        self.config = yaml.safe_load((self.run_dir / "config.yaml").read_text())

    def run_path(self, name: str | None) -> Path:
        if name is not None and run_name_problem(name):  # figures read inside --out only
            raise SpecError(str(self.run_dir), f"a figure reads run {name!r}: {run_name_problem(name)}")
        path = self.run_dir if name is None else self.out / name
        if not path.exists():
            raise MissingInput(f"run {name!r} has no results under {self.out} (run its config first)")
        return path

    def timeseries(self, run: str | None = None) -> dict:
        return read_csv(self.run_path(run) / "timeseries.csv")

    def metrics(self, run: str | None = None) -> dict:
        return json.loads((self.run_path(run) / "metrics.json").read_text())

    def table(self, filename: str, run: str | None = None) -> list[dict]:
        if run_name_problem(filename) or "/" in filename:  # a file of the run directory itself
            raise SpecError(str(self.run_dir), f"a figure reads file {filename!r}: expected a file name of the run")
        with open(self.run_path(run) / filename, newline="") as handle:
            return list(csv.DictReader(handle))

    def sweep_points(self, run: str | None = None) -> list[tuple[dict, dict | None]]:
        """Each sweep point's sweep.csv row and its timeseries (None if not saved or failed)."""
        path = self.run_path(run)
        rows = self.table("sweep.csv", run)
        points = []
        for row in rows:
            series = path / "runs" / row["index"] / "timeseries.csv"
            points.append((row, read_csv(series) if series.exists() else None))
        return points


def measured(value, spec: str = ".2g") -> str:
    """A metric for a caption or title: ``not measured`` for None (a non-finite value, e.g. an ablated run)."""
    return "not measured" if value is None else format(value, spec)


def new_figure(*args, **kwargs):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt.subplots(*args, **kwargs)


def save(fig, path: Path) -> None:
    import matplotlib.pyplot as plt

    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp-{os.getpid()}.png")
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def paper_of(spec) -> str:
    """The paper a run belongs to: ``paper:``, else the first segment of its name."""
    return spec.paper or spec.name.split("/")[0]


def paper_figures_dir(out: Path, spec) -> Path:
    return Path(out) / paper_of(spec) / "figures"


def draw_figures(spec, run_dir: Path, out: Path, share: bool = True, failed: bool = False) -> list[Path]:
    """Draw every figure of ``spec`` into ``run_dir/figures`` and (``share``) copy it to the paper's figures
    (``OUT/<paper>/figures``); a figure whose inputs are missing is skipped with a warning, as is one whose
    files a ``failed`` run did not get to write. A run made with ``--set`` overrides does not share: it is
    not the paper's configuration, so it never replaces a paper figure."""
    written = []
    for figure in spec.figures:
        ctx = FigureContext(run_dir, out)
        try:
            fig = figure.draw(ctx)
        except MissingInput as exc:
            print(f"warning: figure {figure.id} of {spec.name} skipped: {exc}", file=sys.stderr)
            continue
        except FileNotFoundError as exc:  # the spec asks a figure of files its run does not write
            if failed:
                print(f"warning: figure {figure.id} of {spec.name} skipped: the run failed before writing "
                      f"{Path(exc.filename).name}", file=sys.stderr)
                continue
            raise SpecError(spec.name, f"figure `{figure.id}` ({figure.type}) reads {exc.filename}, which the run "
                                       "does not write (e.g. a sweep figure on a run without `sweep:`)") from None
        if figure.title:
            fig.suptitle(figure.title)
        target = run_dir / "figures" / f"{figure.id}.png"
        save(fig, target)
        if not share:
            written.append(target)
            continue
        shared = paper_figures_dir(out, spec) / target.name
        shared.parent.mkdir(parents=True, exist_ok=True)
        tmp = shared.with_name(f".{shared.name}.tmp-{os.getpid()}")
        shutil.copyfile(target, tmp)
        os.replace(tmp, shared)
        written.append(shared)
    return written

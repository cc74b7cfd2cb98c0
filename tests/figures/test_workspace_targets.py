"""workspace_targets marks each unreached point's end, and another sweep's ends over the same points."""

import csv

import pytest
import yaml

from pfnav.figures.base import FigureContext, MissingInput
from pfnav.figures.workspace import WorkspaceTargetsSpec

CONFIG = {"plant": {"type": "polar_arm"}, "initial": {"theta": 0.785, "r": 2.83},
          "obstacles": [{"name": "rect", "shape": {"type": "rectangle", "xmin": 0.6, "xmax": 6.0, "ymin": 0.8,
                                                   "ymax": 1.2}}],
          "controller": {"terms": []}}


def write_sweep(run, ends, reached):
    run.mkdir(parents=True)
    (run / "config.yaml").write_text(yaml.safe_dump(CONFIG))
    with open(run / "sweep.csv", "w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["index", "controller.goal[0]", "controller.goal[1]", "status", "reached", "collided",
                         "final_state.x", "final_state.y"])
        for i, ((x, y), hit) in enumerate(zip(ends, reached, strict=True)):
            writer.writerow([i, 1.0 + i, -0.3, "ok", hit, False, x, y])


def labels(fig):
    return {text.get_text() for text in fig.axes[0].get_legend().get_texts()}


def test_end_points_of_this_sweep_and_of_the_paired_one(tmp_path):
    write_sweep(tmp_path / "p" / "ppc", [(1.4, 1.4), (2.0, 1.45), (3.0, -0.3)], [False, False, True])
    write_sweep(tmp_path / "p" / "lac", [(1.4, 1.4), (2.0, 1.45), (3.0, -0.3)], [False, False, True])
    spec = WorkspaceTargetsSpec(id="t", end_points=True, ends_of="p/ppc")
    drawn = labels(spec.draw(FigureContext(tmp_path / "p" / "lac", tmp_path)))
    assert {"end points, not reached (2)", "end points of ppc (2)", "reached (1/3)", "not reached (2/3)"} <= drawn
    plain = labels(WorkspaceTargetsSpec(id="t").draw(FigureContext(tmp_path / "p" / "lac", tmp_path)))
    assert not any(label.startswith("end points") for label in plain)
    with pytest.raises(MissingInput):
        WorkspaceTargetsSpec(id="t", ends_of="p/absent").draw(FigureContext(tmp_path / "p" / "lac", tmp_path))

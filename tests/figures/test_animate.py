"""`pfnav animate RUN_DIR` on a tiny harmonic_smc run: a GIF of the robot, the moving obstacles and their
security circles; bad run directories are one clear error (exit 2)."""

from pathlib import Path

import numpy as np
from PIL import Image
from typer.testing import CliRunner

from pfnav.cli import app
from pfnav.figures.animate import frame_indices

runner = CliRunner()
SCENARIO = Path(__file__).resolve().parents[2] / "configs" / "harmonic_smc" / "scenario.yaml"


def test_frame_indices_are_even_and_keep_both_ends():
    np.testing.assert_array_equal(frame_indices(11, 3), [0, 5, 10])
    np.testing.assert_array_equal(frame_indices(4, 100), [0, 1, 2, 3])


def test_animate_a_tiny_run_to_a_gif(tmp_path):
    out = tmp_path / "results"
    ran = runner.invoke(app, ["run", str(SCENARIO), "--out", str(out), "--set", "sim.t_final=2.0",
                              "--set", "sim.dt=0.02", "--set", "sim.record_dt=0.2", "--set", "expect=[]",
                              "--set", "figures=[]"])
    assert ran.exit_code == 0, ran.output
    run_dir = out / "harmonic_smc" / "scenario"
    gif = tmp_path / "scene.gif"
    result = runner.invoke(app, ["animate", str(run_dir), "--output", str(gif), "--fps", "5"])
    assert result.exit_code == 0, result.output
    with Image.open(gif) as image:
        assert image.n_frames == 11  # t = 0, 0.2, ..., 2.0 s
        first = np.asarray(image.convert("RGB"), dtype=float)
        image.seek(image.n_frames - 1)
        last = np.asarray(image.convert("RGB"), dtype=float)
    assert np.abs(first - last).mean() > 0.1  # the robot and the obstacles moved between the frames


def test_animate_rejects_what_is_not_a_run(tmp_path):
    result = runner.invoke(app, ["animate", str(tmp_path)])
    assert result.exit_code == 2
    assert "no config.yaml" in result.output and "Traceback" not in result.output


def test_animate_bad_options_are_one_line_exit_2(tmp_path):
    """fps 0 divided by zero and 0 frames indexed an empty list in matplotlib: both were tracebacks."""
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    (run_dir / "config.yaml").write_text("name: run\n")
    (run_dir / "timeseries.csv").write_text("t,x,y,phi\n0,0,0,0\n1,1,0,0\n")
    for options, expected in ((["--fps", "0"], "--fps: expected at least 1 frame per second, got 0"),
                              (["--max-frames", "0"], "--max-frames: expected at least 1 frame, got 0"),
                              (["--until", "-5"], "--until: expected a time from the run's start t = 0 s on")):
        result = runner.invoke(app, ["animate", str(run_dir), *options])
        assert result.exit_code == 2, result.output
        assert expected in result.output and "Traceback" not in result.output
    assert not (run_dir / "figures").exists()
    drawn = runner.invoke(app, ["animate", str(run_dir), "--output", str(tmp_path / "a.gif"), "--until", "0"])
    assert drawn.exit_code == 0, drawn.output
    with Image.open(tmp_path / "a.gif") as image:
        assert image.n_frames == 1

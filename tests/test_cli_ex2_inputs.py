"""Bad Example-2 input through the CLI (typer's CliRunner, files in tmp_path): one clear paragraph, exit 2."""

import pytest
from typer.testing import CliRunner

from pfnav.cli import app

runner = CliRunner()

SPEC = """
paper: demo
plant: {{type: polar_arm}}
controller:
  goal: {goal}
  terms:
    - {{type: pd_goal, name: goal, kp: 0.5, kd: 3.0, space: joint}}
    - {{type: harmonic_ppc, name: ppc, band: {{width: {width}, spacing: 0.02}}}}
obstacles:
  - name: rect
    shape: {{type: rectangle, xmin: {xmin}, xmax: 6.0, ymin: 0.8, ymax: {ymax}}}
initial: {{theta: 0.7853981633974483, r: {r}}}
sim: {{t_final: 0.1, dt: 0.02}}
"""
GOOD = {"goal": "[1.5, 0.3]", "width": 0.3, "xmin": 0.6, "ymax": 1.2, "r": 2.8284271247461903}


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"width": 0.0}, "greater than 0"),
        ({"width": -0.2}, "greater than 0"),
        ({"goal": "[3.0, 1.0]"}, "the goal [3.0, 1.0] lies inside obstacle 'rect'"),
        ({"r": 1.414213562373095}, "the start"),  # (1, 1): inside the rectangle
        ({"xmin": 6.0}, "empty or inverted rectangle"),
        ({"ymax": 0.5}, "empty or inverted rectangle"),
    ],
    ids=["band-width-zero", "band-width-negative", "target-inside", "start-inside", "empty-rect", "inverted-rect"],
)
@pytest.mark.parametrize("command", ["validate", "run"])
def test_bad_example2_input_exits_2(tmp_path, command, change, message):
    config = tmp_path / "bad.yaml"
    config.write_text(SPEC.format(**{**GOOD, **change}))
    args = [command, str(config)] + (["--out", str(tmp_path / "out")] if command == "run" else [])
    result = runner.invoke(app, args)
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert "Traceback" not in result.output
    assert not (tmp_path / "out").exists()


def test_the_good_spec_runs(tmp_path):
    config = tmp_path / "good.yaml"
    config.write_text(SPEC.format(**GOOD))
    result = runner.invoke(app, ["run", str(config), "--out", str(tmp_path / "out")])
    assert result.exit_code == 0, result.output

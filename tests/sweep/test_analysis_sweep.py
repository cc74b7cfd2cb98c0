"""An analysis config with a sweep gives one sweep.csv row per point with that point's metrics."""

import csv

from typer.testing import CliRunner

from pfnav.cli import app


def test_a_bifurcation_analysis_sweeps_over_the_sensor_cone(tmp_path, write_yaml, configs):
    config = write_yaml("cone.yaml", f"""
extends: {configs / "attractor_dynamics/fig5_nlad.yaml"}
name: cone
analysis:
  distances: {{d_min: 0.1, d_max: 0.7, step: 0.01}}
  n_grid: 256
  bands: null
figures: []
expect:
  - {{metric: pitchfork.measured, op: approx, value: 0.65, abs: 0.011, over: all,
     claim: "the pitchfork does not move with the sensor cone"}}
sweep:
  grid:
    analysis.heading.nlad.sensors.dtheta_deg: [70.0, 88.75, 100.0]
  save_timeseries: {{first: 1}}
""")
    result = CliRunner().invoke(app, ["run", str(config), "--out", str(tmp_path), "--workers", "2"])
    assert result.exit_code == 0, result.output
    with open(tmp_path / "cone" / "sweep.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [r["analysis.heading.nlad.sensors.dtheta_deg"] for r in rows] == ["70.0", "88.75", "100.0"]
    assert all(r["status"] == "ok" for r in rows)
    measured = {float(r["pitchfork.measured"]) for r in rows}
    assert len(measured) == 1 and abs(measured.pop() - 0.65) <= 0.01  # set by beta1, beta2, lambda_t only
    transitions = [r["transitions"] for r in rows]
    assert len(set(transitions)) == 3  # but the cone moves the near transition: each point got its own value
    assert (tmp_path / "cone" / "runs" / "0" / "bifurcation.csv").exists()
    assert not (tmp_path / "cone" / "runs" / "1").exists()

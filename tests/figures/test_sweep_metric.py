"""sweep_metric: a metric or a rate (Wilson intervals) against swept parameters, from sweep.csv."""

import pytest
from typer.testing import CliRunner

from pfnav.analysis.claims import wilson_interval
from pfnav.cli import app
from pfnav.figures.sweep_metric import SweepMetricSpec
from tests.specs import POINT_MASS

SWEEP = POINT_MASS + """initial: {x: 1.0}
sim: {t_final: 10.0, dt: 0.01}
sweep:
  grid:
    initial.x: [0.5, 1.0, 2.0]
    controller.terms[0].kp: [0.5, 2.0]
figures:
  - {type: sweep_metric, id: rate, x: initial.x, metric: final_goal_error, op: le, value: 0.05}
  - {type: sweep_metric, id: map, x: initial.x, y: "controller.terms[0].kp", metric: settling_time}
"""


def rows():
    """Six points at x = 1, 2: at x = 1 two of three succeed, at x = 2 one ran and failed, one failed to run."""
    data = [("1", "ok", "0.01"), ("1", "ok", "0.02"), ("1", "ok", "0.3"), ("2", "ok", "0.4"), ("2", "failed", "")]
    return [{"index": str(i), "a": x, "status": s, "error": "", "e": e} for i, (x, s, e) in enumerate(data)]


def test_the_rate_per_value_is_the_claims_rate_with_its_wilson_interval():
    spec = SweepMetricSpec(id="r", x="a", metric="e", op="le", value=0.05)
    groups = spec._groups(rows(), "a")
    assert list(groups) == [(1,), (2,)]
    share, low, high, n = spec._rate(groups[(1,)])
    assert (share, n) == (pytest.approx(2 / 3), 3) and (low, high) == wilson_interval(2, 3)
    assert spec._rate(groups[(2,)])[3] == 2  # the failed point is a non-success
    excluded = SweepMetricSpec(id="r", x="a", metric="e", op="le", value=0.05, failed_points="exclude")
    assert excluded._rate(groups[(2,)])[3] == 1
    median = SweepMetricSpec(id="m", x="a", metric="e")
    assert median._aggregate(groups[(1,)]) == pytest.approx(0.02)


def test_a_sweep_draws_both_figures_and_an_unswept_axis_is_refused(tmp_path, write_yaml):
    config = write_yaml("sweep.yaml", SWEEP)
    result = CliRunner().invoke(app, ["run", str(config), "--out", str(tmp_path / "out"), "--workers", "1"])
    assert result.exit_code == 0, result.output
    for name in ("rate", "map"):
        assert (tmp_path / "out" / "sweep" / "figures" / f"{name}.png").stat().st_size > 10_000
    bad = write_yaml("bad.yaml", SWEEP.replace("x: initial.x, metric: final_goal_error", "x: initial.v, metric: "
                                                                                          "final_goal_error"))
    refused = CliRunner().invoke(app, ["validate", str(bad)])
    assert refused.exit_code == 2 and "which the sweep does not vary" in refused.stderr
    with pytest.raises(ValueError, match="both `op` and `value`"):
        SweepMetricSpec(id="r", x="a", metric="e", op="le")

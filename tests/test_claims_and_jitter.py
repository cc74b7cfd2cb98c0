"""path_jitter (a generic shakiness metric) and claims that compare with another run (value_from)."""

import json

import numpy as np
import pytest

from pfnav.analysis.claims import evaluate
from pfnav.analysis.metrics import path_jitter
from pfnav.spec.model import ClaimSpec


def test_path_jitter_is_zero_on_straight_lines_and_grows_with_wiggles():
    t = np.linspace(0.0, 10.0, 1001)
    straight = np.stack([t**2, 0.5 * t**2], axis=1)  # accelerating along a line
    assert path_jitter(t, straight) == pytest.approx(0.0, abs=1e-9)
    circle = np.stack([np.cos(t), np.sin(t)], axis=1)  # unit speed, unit radius: a_n = 1
    assert path_jitter(t, circle) == pytest.approx(1.0, rel=5e-3)  # one-sided ends
    small, large = (np.stack([t, a * np.sin(3 * t)], axis=1) for a in (0.01, 0.05))
    assert path_jitter(t, large) > 4 * path_jitter(t, small) > 0
    assert path_jitter(t, t[:, None]) == 0.0  # 1-D paths have no normal acceleration
    assert path_jitter(t[:2], circle[:2]) is None


def claim(**kw):
    return ClaimSpec(kind="check", metric="path_jitter", op="gt", claim="shakier", **kw)


def test_value_from_reads_the_other_run(tmp_path):
    (tmp_path / "p" / "smooth").mkdir(parents=True)
    (tmp_path / "p" / "smooth" / "metrics.json").write_text(json.dumps({"path_jitter": 0.1, "peak": {"u": 2}}))
    c = claim(value_from={"run": "p/smooth", "factor": 1.5})
    assert evaluate(c, {"path_jitter": 0.16}, out=tmp_path).passed
    result = evaluate(c, {"path_jitter": 0.14}, out=tmp_path)
    assert not result.passed and "p/smooth:path_jitter (0.1) = 0.15" in result.expected
    other = ClaimSpec(kind="check", metric="a", op="lt", claim="x", value_from={"run": "p/smooth", "metric": "peak.u"})
    assert evaluate(other, {"a": 1.0}, out=tmp_path).passed
    missing = evaluate(claim(value_from={"run": "p/absent"}), {"path_jitter": 1.0}, out=tmp_path)
    assert not missing.passed and "run p/absent first" in missing.expected
    points = [{"path_jitter": v} for v in (0.2, 0.3)]
    swept = ClaimSpec(kind="check", metric="path_jitter", op="gt", claim="x", over="all",
                      value_from={"run": "p/smooth"})
    assert evaluate(swept, {}, points, out=tmp_path).passed


def test_a_claim_needs_exactly_one_value():
    from pydantic import ValidationError

    with pytest.raises(ValidationError, match="exactly one"):
        claim()
    with pytest.raises(ValidationError, match="exactly one"):
        claim(value=1.0, value_from={"run": "a"})


def test_a_metric_that_is_not_measured_fails_saying_so():
    """A misspelt metric names the closest one; on a sweep, a rate with only `max_rate` does not pass on
    nothing (it did: 0/n points hold, <= 10 %)."""
    metrics = {"final_time": 5.0, "state_min": {"x": 0.1, "y": -0.2}, "heading_variation": None}
    typo = evaluate(ClaimSpec(kind="check", metric="final_tim", op="ge", value=1, claim="c"), metrics)
    assert not typo.passed and typo.measured == "no metric `final_tim`; did you mean `final_time`?"
    nested = evaluate(ClaimSpec(kind="check", metric="state_min.z", op="ge", value=0, claim="c"), metrics)
    assert not nested.passed and nested.measured.startswith("no metric `state_min.z`; did you mean `state_min.")
    null = evaluate(ClaimSpec(kind="check", metric="heading_variation", op="ge", value=0, claim="c"), metrics)
    assert not null.passed and null.measured is None  # present but undefined for this run: a plain failure
    points = [{"status": "ok", "final_time": 5.0}, {"status": "ok", "final_time": 6.0}]
    rate = ClaimSpec(kind="check", metric="final_tim", op="ge", value=1, claim="c", over="rate", max_rate=0.1)
    result = evaluate(rate, {}, points)
    assert not result.passed and result.measured == "no point has a value for `final_tim`"
    held = evaluate(ClaimSpec(kind="check", metric="final_time", op="ge", value=5.5, claim="c", over="rate",
                              max_rate=0.5), {}, points)
    assert held.passed and held.measured.startswith("1/2 = 50%")

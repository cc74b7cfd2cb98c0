"""Quantile claims over a sweep (`over: quantile, q:`) and what a failed point counts as (`failed_points`)."""

import numpy as np
import pytest

from pfnav.analysis.claims import evaluate
from pfnav.spec.model import ClaimSpec

ARRIVALS = [12.0, 14.0, 15.0, 16.0, 17.0, 18.0, 19.0, 20.0, 25.0, 40.0]


def points(values, failed=()):
    return [{"status": "failed" if i in failed else "ok", "error": "", "settling_time": None if i in failed else v}
            for i, v in enumerate(values)]


def claim(**kw):
    return ClaimSpec(kind="check", metric="settling_time", claim="arrives", **kw)


def test_the_90th_percentile_is_numpys_linear_quantile():
    c = claim(op="le", value=26.0, over="quantile", q=0.9)
    result = evaluate(c, {}, points(ARRIVALS))
    assert result.measured == pytest.approx(np.quantile(ARRIVALS, 0.9)) == pytest.approx(26.5)
    assert not result.passed and result.expected == "quantile 0.9 <= 26.0"
    assert evaluate(claim(op="le", value=18.0, over="quantile", q=0.5), {}, points(ARRIVALS)).passed  # median 17.5


def test_a_failed_point_fails_an_aggregate_unless_excluded():
    data = points(ARRIVALS, failed={9})
    assert evaluate(claim(op="le", value=30.0, over="quantile", q=0.9), {}, data).measured is None
    excluded = evaluate(claim(op="le", value=30.0, over="quantile", q=0.9, failed_points="exclude"), {}, data)
    assert excluded.passed and excluded.measured == pytest.approx(np.quantile(ARRIVALS[:9], 0.9))
    assert "failed points excluded" in excluded.expected


def test_failed_points_in_a_rate_count_as_failures_successes_or_nothing():
    data = points(ARRIVALS, failed={8, 9})  # the 8 that ran all arrive by 20 s
    rates = {how: evaluate(claim(op="le", value=20.0, over="rate", min_rate=0.9, failed_points=how), {}, data)
             for how in ("fail", "pass", "exclude")}
    assert rates["fail"].measured.startswith("8/10 = 80%") and not rates["fail"].passed
    assert rates["pass"].measured.startswith("10/10 = 100%") and rates["pass"].passed
    assert rates["exclude"].measured.startswith("8/8 = 100%") and rates["exclude"].passed


@pytest.mark.parametrize("fields", [{"over": "quantile"}, {"over": "mean", "q": 0.5}, {"failed_points": "exclude"},
                                    {"over": "mean", "failed_points": "pass"}])
def test_inconsistent_fields_are_refused(fields):
    with pytest.raises(ValueError):
        claim(op="le", value=1.0, **fields)


def test_where_selects_the_points_of_one_parameter_value():
    data = [{"status": "ok", "error": "", "parameters": {"k": k, "seed": s}, "reached": k > 0}
            for k in (0.0, 3.0) for s in (0, 1, 2)]
    with_swirl = ClaimSpec(kind="check", metric="reached", op="eq", value=True, over="rate", min_rate=1.0,
                           where={"k": 3.0}, claim="the swirl reaches")
    result = evaluate(with_swirl, {}, data)
    assert result.passed and result.measured.startswith("3/3") and "where k = 3.0" in result.expected
    assert not evaluate(ClaimSpec(**{**with_swirl.model_dump(), "where": {"k": 0.0}}), {}, data).passed
    unknown = evaluate(ClaimSpec(**{**with_swirl.model_dump(), "where": {"kp": 3.0}}), {}, data)
    assert not unknown.passed and "does not vary" in unknown.measured
    with pytest.raises(ValueError, match="needs `over:`"):
        ClaimSpec(kind="check", metric="reached", op="eq", value=True, where={"k": 3.0}, claim="x")


def test_an_analysis_metric_that_is_not_finite_is_unmeasured():
    """An ablated or diverged analysis run gives NaN/inf metrics: they are written as null and fail their
    claims (metrics.json is JSON; `pfnav power tentacle` ended on a NaN in passive_energy under an ablation)."""
    from pfnav.analysis.base import unmeasured_if_not_finite
    from pfnav.analysis.claims import compare

    metrics = {"a": float("nan"), "b": {"c": [1.0, float("inf"), np.float64("-inf")], "d": 2}, "e": "ok"}
    assert unmeasured_if_not_finite(metrics) == {"a": None, "b": {"c": [1.0, None, None], "d": 2}, "e": "ok"}
    assert not compare(None, "le", 1.0, 0.0, 0.0) and not compare(float("nan"), "le", 1.0, 0.0, 0.0)

"""Claim kinds (paper / check / finding), rates over sweep points with Wilson intervals, figure verdicts."""

import pytest
from pydantic import ValidationError

from pfnav.analysis.claims import ClaimResult, evaluate, figure_verdict, summarise, wilson_interval
from pfnav.spec.model import ClaimSpec


def test_wilson_interval_matches_the_closed_form():
    # Wilson (1927): centre (k + z^2/2)/(n + z^2), half width z/(n + z^2) sqrt(k(n-k)/n + z^2/4)
    k, n, z = 47, 50, 1.959963984540054
    centre = (k + z**2 / 2) / (n + z**2)
    half = z / (n + z**2) * (k * (n - k) / n + z**2 / 4) ** 0.5
    low, high = wilson_interval(k, n)
    assert low == pytest.approx(centre - half, rel=1e-9) and high == pytest.approx(centre + half, rel=1e-9)
    assert wilson_interval(0, 0) == (0.0, 1.0)
    assert wilson_interval(20, 20)[1] == pytest.approx(1.0) and wilson_interval(20, 20)[0] < 1.0


def rate_claim(**kw):
    return ClaimSpec(kind="paper", quote="reaches the target", claim="reached", metric="reached", op="eq",
                     value=True, over="rate", **kw)


def test_rate_claim_passes_within_its_bounds_and_reports_the_interval():
    points = [{"reached": True}] * 47 + [{"reached": False}] * 3
    result = evaluate(rate_claim(min_rate=0.9), {}, points)
    assert result.passed and result.measured.startswith("47/50 = 94% (95% Wilson 84%-98%)")
    assert not evaluate(rate_claim(min_rate=0.95), {}, points).passed
    assert not evaluate(rate_claim(max_rate=0.5), {}, points).passed
    assert evaluate(rate_claim(min_rate=0.5, max_rate=0.95), {}, points).passed
    missing = [{"reached": None}] * 2 + [{"reached": True}] * 2  # a failed point counts as not satisfying
    assert evaluate(rate_claim(min_rate=0.5), {}, missing).measured.startswith("2/4")
    assert not evaluate(rate_claim(min_rate=0.5), {}, []).passed  # no points: no evidence


def test_kinds_need_their_words():
    with pytest.raises(ValidationError, match="needs `quote:`"):
        ClaimSpec(kind="paper", claim="c", metric="m", op="ge", value=0)
    with pytest.raises(ValidationError, match="needs `note:`"):
        ClaimSpec(kind="finding", quote="q", claim="c", metric="m", op="ge", value=0)
    with pytest.raises(ValidationError, match="kind"):
        ClaimSpec(kind="bogus", claim="c", metric="m", op="ge", value=0)
    with pytest.raises(ValidationError, match="min_rate"):
        ClaimSpec(kind="check", claim="c", metric="m", op="ge", value=0, over="rate")
    with pytest.raises(ValidationError, match="min_rate"):
        ClaimSpec(kind="check", claim="c", metric="m", op="ge", value=0, min_rate=0.5)
    ok = ClaimSpec(kind="check", claim="c", metric="m", op="ge", value=0)
    assert evaluate(ok, {"m": 1}).kind == "check"


def result(kind, passed):
    return ClaimResult("c", "m", 1, ">= 0", passed, "fig1", kind, "q", None)


def test_figure_verdicts_and_summary_follow_the_claims():
    assert figure_verdict([result("paper", True), result("check", False)]) == "reproduced"
    assert figure_verdict([result("paper", True), result("finding", True)]) == "partly"
    assert figure_verdict([result("paper", True), result("paper", False)]) == "partly"
    assert figure_verdict([result("paper", False), result("finding", True)]) == "not reproduced"
    assert figure_verdict([result("check", True)]) == "no paper claim"
    counts = summarise([result("paper", True), result("paper", False), result("finding", True),
                        result("check", True), result(None, True)])
    assert counts == {"paper_reproduced": 1, "paper_stated": 3, "paper_failed": 1, "findings": 1,
                      "findings_changed": 0, "checks": 1, "checks_failed": 0, "unaudited": 1}

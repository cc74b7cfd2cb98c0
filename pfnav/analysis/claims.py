"""Claims: ``expect:`` entries evaluated against measured metrics (never against hand-typed results)."""

from __future__ import annotations

import csv
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

SYMBOL = {"ge": ">=", "le": "<=", "gt": ">", "lt": "<", "eq": "==", "approx": "~="}


KINDS = ("paper", "check", "finding")


@dataclass
class ClaimResult:
    claim: str
    metric: str
    measured: Any
    expected: str
    passed: bool
    figure: str | None = None
    kind: str | None = None
    quote: str | None = None
    note: str | None = None

    @property
    def reproduces(self) -> bool:
        """A paper statement reproduced: a passing ``paper`` claim (a passing ``finding`` only pins a
        difference from the paper, a ``check`` is not reproduction)."""
        return self.kind == "paper" and self.passed

    def as_dict(self) -> dict:
        return asdict(self)


def lookup(metrics: dict, path: str) -> Any:
    node: Any = metrics
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def _has(metrics: Any, path: str) -> bool:
    node = metrics
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            return False
        node = node[part]
    return True


def _paths(metrics: dict, prefix: str = "") -> list[str]:
    """Every dotted metric path of a metrics record (``state_min.x``)."""
    paths = []
    for key, value in metrics.items():
        paths += _paths(value, f"{prefix}{key}.") if isinstance(value, dict) else [f"{prefix}{key}"]
    return paths


def missing_metric(metric: str, records: list[dict]) -> str | None:
    """Why a claim's metric cannot be measured when no record has it (a typo, say), naming the closest one;
    None when some record has it (a null value, e.g. a metric the run does not define, stays a failure)."""
    import difflib

    if not records or any(_has(r, metric) for r in records):
        return None
    known = sorted({p for r in records for p in _paths(r)})
    close = difflib.get_close_matches(metric, known, n=1)
    return f"no metric `{metric}`" + (f"; did you mean `{close[0]}`?" if close else "")


def unmeasured_points(metric: str, points: list[dict]) -> str | None:
    """Why a sweep claim cannot be measured when no point has a value for its metric (a typo, say): a rate
    with only a `max_rate` would otherwise pass on nothing. None when some point has a value."""
    if not points or any(lookup(p, metric) is not None for p in points):
        return None
    return f"no point has a value for `{metric}`"


def compare(measured: Any, op: str, value: Any, rel: float, abs_tol: float) -> bool:
    if measured is None or (isinstance(measured, float) and math.isnan(measured)):
        return False
    if op == "eq":
        return measured == value
    measured, value = float(measured), float(value)
    if op == "approx":
        return math.isclose(measured, value, rel_tol=rel, abs_tol=abs_tol)
    return {"ge": measured >= value, "le": measured <= value, "gt": measured > value, "lt": measured < value}[op]


def reference_value(claim, out: Path | None, points: list[dict] | None = None) -> tuple[Any, str]:
    """``claim.value``, or ``factor *`` the other run's metric (``claim.value_from``), and its description.
    With ``value_from.paired`` (sweeps): one reference per point, from the other sweep's paired row."""
    ref = claim.value_from
    if ref is None:
        return claim.value, str(claim.value)
    metric = ref.metric or claim.metric
    scale = "" if ref.factor == 1.0 else f"{ref.factor:g} x "
    label = f"{scale}{ref.run}:{metric}"
    if ref.paired:
        rows, problem = paired_rows(ref.run, points, out)
        if rows is None:
            return None, f"{label} of the same point ({problem})"
        return [None if v is None else ref.factor * v for v in (_number(r.get(metric)) for r in rows)], (
            f"{label} of the same point")
    other, problem = _other_metrics(ref.run, out)
    if other is None:
        return None, f"{label} ({problem})"
    value = lookup(other, metric)
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None, f"{label} (not a number: {value!r})"
    scaled = ref.factor * float(value)
    return scaled, f"{label}" + (f" ({float(value):.6g})" if scale else "") + f" = {scaled:.6g}"


def _other_metrics(run: str, out: Path | None) -> tuple[dict | None, str]:
    """Another run's metrics.json under the output root, or None and why not."""
    path = Path(out or ".") / run / "metrics.json"
    if not path.exists():
        return None, f"no results at {path}: run {run} first"
    return json.loads(path.read_text()), ""


def _number(value: Any) -> float | None:
    if isinstance(value, bool) or value is None or value == "":
        return None
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return None if math.isnan(number) else number


def _distance(here: dict, there: dict, metrics: list[str], get) -> float | None:
    """Euclidean distance between ``metrics`` in two metric records (None if one is missing)."""
    a = [_number(lookup(here, m)) for m in metrics]
    b = [_number(get(there, m)) for m in metrics]
    if any(v is None for v in a + b):
        return None
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b, strict=True)))


def paired_rows(run: str, points: list[dict] | None, out: Path | None) -> tuple[list[dict] | None, str]:
    """The other sweep's sweep.csv rows, one per point of this sweep: the same index and the same sweep
    parameters (the same points of two configs); a failed point on either side gives an empty row. Returns
    the rows, or None and why they do not pair."""
    path = Path(out or ".") / run / "sweep.csv"
    if not path.exists():
        return None, f"no sweep.csv at {path}: run {run}, a sweep, first"
    with open(path, newline="") as handle:
        rows = list(csv.DictReader(handle))
    points = points or []
    if len(rows) != len(points):
        return None, f"cannot pair: {len(points)} points here, {len(rows)} in {run}"
    paired = []
    for i, (point, row) in enumerate(zip(points, rows, strict=True)):
        differ = [p for p, v in point.get("parameters", {}).items() if row.get(p) != str(v)]
        if row.get("index") != str(i) or differ:
            return None, f"cannot pair point {i}: {', '.join(differ) or 'index'} differ in {run}"
        paired.append(row if point.get("status") == "ok" and row.get("status") == "ok" else {})
    return paired, ""


def distances(claim, metrics: dict, points: list[dict] | None, out: Path | None) -> tuple[Any, str]:
    """``claim.distance_from``: the distance between this run's metrics and the other run's, one value for
    a single run, one per point for a sweep (:func:`paired_rows`). Returns the value(s), or None and the
    reason."""
    ref = claim.distance_from
    label = f"|{', '.join(ref.metrics)} - {ref.run}'s|"
    if claim.over is None:
        other, problem = _other_metrics(ref.run, out)
        if other is None:
            return None, f"{label} ({problem})"
        return _distance(metrics, other, ref.metrics, lookup), label
    rows, problem = paired_rows(ref.run, points, out)
    if rows is None:
        return None, f"{label} ({problem})"
    return [_distance(p, r, ref.metrics, lambda r, m: r.get(m)) if r else None
            for p, r in zip(points, rows, strict=True)], label


def wilson_interval(successes: int, trials: int, confidence: float = 0.95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (scipy's ``binomtest``)."""
    if trials == 0:
        return 0.0, 1.0
    from scipy.stats import binomtest

    interval = binomtest(successes, trials).proportion_ci(confidence_level=confidence, method="wilson")
    return float(interval.low), float(interval.high)


def rate_text(successes: int, trials: int) -> str:
    low, high = wilson_interval(successes, trials)
    share = successes / trials if trials else float("nan")
    return f"{successes}/{trials} = {share:.0%} (95% Wilson {low:.0%}-{high:.0%})"


def _rate_bounds(claim) -> str:
    parts = []
    if claim.min_rate is not None:
        parts.append(f">= {claim.min_rate:.0%}")
    if claim.max_rate is not None:
        parts.append(f"<= {claim.max_rate:.0%}")
    return " and ".join(parts)


def expected_text(claim, value_text: str | None = None) -> str:
    text = f"{SYMBOL[claim.op]} {value_text if value_text is not None else claim.value}"
    if claim.op == "approx":
        text += f" (rel {claim.rel:g}, abs {claim.abs:g})"
    if claim.over == "rate":
        text = f"rate of points with {claim.metric} {text}: {_rate_bounds(claim)}"
    elif claim.over == "quantile":
        text = f"quantile {claim.q:g} {text}"
    elif claim.over:
        text = f"{claim.over}: {text}" if claim.over in ("all", "any") else f"{claim.over} {text}"
    if getattr(claim, "where", None):
        text += " where " + ", ".join(f"{k} = {v}" for k, v in claim.where.items())
    failed = getattr(claim, "failed_points", "fail")
    if failed != "fail":
        text += f" (failed points {'count as passing' if failed == 'pass' else 'excluded'})"
    return text


def selected(claim, points: list[dict] | None) -> tuple[list[dict] | None, str | None]:
    """The sweep points ``claim.where`` selects (all without it), or None and why none can be selected."""
    where = getattr(claim, "where", None)
    if not where or points is None:
        return points, None
    known = set(points[0].get("parameters", {})) if points else set()
    unknown = sorted(set(where) - known)
    if unknown:
        return None, f"`where` names {unknown[0]!r}, which the sweep does not vary ({', '.join(sorted(known))})"
    chosen = [p for p in points if all(_same_value(p["parameters"][k], v) for k, v in where.items())]
    if not chosen:
        return None, f"no sweep point has {where}"
    return chosen, None


def _same_value(a: Any, b: Any) -> bool:
    if isinstance(a, bool) or isinstance(b, bool) or isinstance(a, str) or isinstance(b, str):
        return a == b
    return math.isclose(float(a), float(b), rel_tol=1e-12, abs_tol=0.0)


def evaluate(claim, metrics: dict, points: list[dict] | None = None, out: Path | None = None) -> ClaimResult:
    """One claim against run metrics, or against every sweep point when ``claim.over`` is set (those that
    ``claim.where`` selects). ``out`` is the output root where ``claim.value_from`` finds the other run
    (default: the working directory)."""
    if getattr(claim, "where", None):
        if any(getattr(claim, ref) is not None and getattr(getattr(claim, ref), "paired", ref == "distance_from")
               for ref in ("value_from", "distance_from")):
            return ClaimResult(claim.claim, claim.metric, "`where` cannot select points of a paired comparison",
                               expected_text(claim), False, claim.figure, claim.kind, claim.quote, claim.note)
        points, problem = selected(claim, points)
        if problem:
            return ClaimResult(claim.claim, claim.metric, problem, expected_text(claim), False, claim.figure,
                               claim.kind, claim.quote, claim.note)
    value, value_text = reference_value(claim, out, points)
    paired, pair_text = distances(claim, metrics, points, out) if claim.distance_from else (None, "")
    if claim.distance_from and paired is None:  # nothing to compare: fail, saying why
        return ClaimResult(claim.claim, claim.metric, None, f"{pair_text} {expected_text(claim, value_text)}",
                           False, claim.figure, claim.kind, claim.quote, claim.note)
    absent = None if claim.distance_from else missing_metric(claim.metric, [metrics]) if claim.over is None \
        else unmeasured_points(claim.metric, points or [])
    if absent:  # nothing to measure: fail, saying why
        return ClaimResult(claim.claim, claim.metric, absent, expected_text(claim, value_text), False,
                           claim.figure, claim.kind, claim.quote, claim.note)
    if claim.over is None:
        measured = paired if claim.distance_from else lookup(metrics, claim.metric)
        passed = value is not None and compare(measured, claim.op, value, claim.rel, claim.abs)
    else:
        values = paired if claim.distance_from else [lookup(p, claim.metric) for p in (points or [])]
        references = value if isinstance(value, list) else [value] * len(values)  # per point if paired
        ran = [p.get("status", "ok") == "ok" for p in points or []] if points else [True] * len(values)
        failed_as = getattr(claim, "failed_points", "fail")
        if failed_as == "exclude":
            kept = [i for i, ok in enumerate(ran) if ok]
            values, references, ran = [values[i] for i in kept], [references[i] for i in kept], [True] * len(kept)
        checks = [(not ok and failed_as == "pass") or (r is not None and compare(v, claim.op, r, claim.rel,
                                                                                           claim.abs))
                  for v, r, ok in zip(values, references, ran, strict=True)]
        if claim.over == "rate":
            successes, trials = sum(checks), len(checks)
            share = successes / trials if trials else None
            measured = rate_text(successes, trials)
            passed = share is not None and (claim.min_rate is None or share >= claim.min_rate) and (
                claim.max_rate is None or share <= claim.max_rate)
        elif claim.over in ("all", "any"):
            passed = bool(checks) and (all(checks) if claim.over == "all" else any(checks))
            measured = f"{sum(checks)}/{len(checks)} points"
        else:
            numbers = [float(v) for v in values if v is not None]
            if len(numbers) < len(values) or not numbers:
                measured = None
            else:
                measured = quantile(numbers, claim.q) if claim.over == "quantile" else {
                    "mean": sum(numbers) / len(numbers), "min": min(numbers), "max": max(numbers)}[claim.over]
            passed = value is not None and compare(measured, claim.op, value, claim.rel, claim.abs)
    if isinstance(measured, float):
        measured = float(f"{measured:.6g}")
    expected = expected_text(claim, value_text)
    if claim.distance_from:
        expected = f"{pair_text} {expected}"
    return ClaimResult(claim.claim, claim.metric, measured, expected, bool(passed), claim.figure,
                       claim.kind, claim.quote, claim.note)


def quantile(numbers: list[float], q: float) -> float:
    """The ``q`` quantile of ``numbers``, linear between order statistics (numpy's default, "type 7")."""
    import numpy as np

    return float(np.quantile(np.asarray(numbers, dtype=float), q))


def summarise(claims: list[ClaimResult]) -> dict:
    """Counts per kind: paper statements reproduced / stated, findings, checks (and their passes)."""
    paper = [c for c in claims if c.kind == "paper"]
    findings = [c for c in claims if c.kind == "finding"]
    checks = [c for c in claims if c.kind == "check"]
    return {
        "paper_reproduced": sum(c.passed for c in paper),
        "paper_stated": len(paper) + len(findings),
        "paper_failed": sum(not c.passed for c in paper),
        "findings": len(findings),
        "findings_changed": sum(not c.passed for c in findings),
        "checks": len(checks),
        "checks_failed": sum(not c.passed for c in checks),
        "unaudited": sum(c.kind is None for c in claims),
    }


def figure_verdict(claims: list[ClaimResult]) -> str:
    """A figure's verdict from its claims: every paper statement about it reproduced and no finding ->
    reproduced; some reproduced but a failure or a finding -> partly; none reproduced -> not reproduced."""
    statements = [c for c in claims if c.kind in ("paper", "finding")]
    if not statements:
        return "no paper claim"
    reproduced = sum(c.reproduces for c in statements)
    if reproduced == len(statements):
        return "reproduced"
    return "partly" if reproduced else "not reproduced"


def _cell_value(text: str) -> Any:
    """A sweep.csv cell as the value the run held: bool, int, float, None (blank) or the text itself."""
    if text == "":
        return None
    if text in ("True", "False"):
        return text == "True"
    for convert in (int, float):
        try:
            return convert(text)
        except ValueError:
            continue
    return text


def points_from_sweep_csv(path: Path, parameters: list[str]) -> list[dict]:
    """A finished sweep's points read back from its sweep.csv, as the claims see them during the run:
    status, error, the swept ``parameters`` and every metric column (nested by its dotted name)."""
    from pfnav.analysis.metrics import put_nested

    points = []
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            point: dict = {"status": row.pop("status"), "error": row.pop("error"),
                           "parameters": {p: _cell_value(row.pop(p, "")) for p in parameters}}
            row.pop("index", None)
            for name, text in row.items():
                put_nested(point, name.split("."), _cell_value(text))
            points.append(point)
    return points

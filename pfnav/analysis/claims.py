"""Claims: ``expect:`` entries evaluated against measured metrics (never against hand-typed results)."""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

SYMBOL = {"ge": ">=", "le": "<=", "gt": ">", "lt": "<", "eq": "==", "approx": "~="}


@dataclass
class ClaimResult:
    claim: str
    metric: str
    measured: Any
    expected: str
    passed: bool
    figure: str | None = None

    def as_dict(self) -> dict:
        return asdict(self)


def lookup(metrics: dict, path: str) -> Any:
    node: Any = metrics
    for part in path.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node


def compare(measured: Any, op: str, value: Any, rel: float, abs_tol: float) -> bool:
    if measured is None or (isinstance(measured, float) and math.isnan(measured)):
        return False
    if op == "eq":
        return measured == value
    measured, value = float(measured), float(value)
    if op == "approx":
        return math.isclose(measured, value, rel_tol=rel, abs_tol=abs_tol)
    return {"ge": measured >= value, "le": measured <= value, "gt": measured > value, "lt": measured < value}[op]


def reference_value(claim, out: Path | None) -> tuple[Any, str]:
    """``claim.value``, or ``factor *`` the other run's metric (``claim.value_from``), and its description."""
    ref = claim.value_from
    if ref is None:
        return claim.value, str(claim.value)
    metric = ref.metric or claim.metric
    scale = "" if ref.factor == 1.0 else f"{ref.factor:g} x "
    label = f"{scale}{ref.run}:{metric}"
    path = Path(out or ".") / ref.run / "metrics.json"
    if not path.exists():
        return None, f"{label} (no results at {path}: run {ref.run} first)"
    value = lookup(json.loads(path.read_text()), metric)
    if isinstance(value, bool) or not isinstance(value, int | float):
        return None, f"{label} (not a number: {value!r})"
    scaled = ref.factor * float(value)
    return scaled, f"{label}" + (f" ({float(value):.6g})" if scale else "") + f" = {scaled:.6g}"


def expected_text(claim, value_text: str | None = None) -> str:
    text = f"{SYMBOL[claim.op]} {value_text if value_text is not None else claim.value}"
    if claim.op == "approx":
        text += f" (rel {claim.rel:g}, abs {claim.abs:g})"
    if claim.over:
        text = f"{claim.over}: {text}" if claim.over in ("all", "any") else f"{claim.over} {text}"
    return text


def evaluate(claim, metrics: dict, points: list[dict] | None = None, out: Path | None = None) -> ClaimResult:
    """One claim against run metrics, or against every sweep point when ``claim.over`` is set. ``out`` is
    the output root where ``claim.value_from`` finds the other run (default: the working directory)."""
    value, value_text = reference_value(claim, out)
    if claim.over is None:
        measured = lookup(metrics, claim.metric)
        passed = value is not None and compare(measured, claim.op, value, claim.rel, claim.abs)
    else:
        values = [lookup(p, claim.metric) for p in (points or [])]
        if claim.over in ("all", "any"):
            checks = [value is not None and compare(v, claim.op, value, claim.rel, claim.abs) for v in values]
            passed = bool(checks) and (all(checks) if claim.over == "all" else any(checks))
            measured = f"{sum(checks)}/{len(checks)} points"
        else:
            numbers = [float(v) for v in values if v is not None]
            if len(numbers) < len(values) or not numbers:
                measured = None
            else:
                measured = {"mean": sum(numbers) / len(numbers), "min": min(numbers), "max": max(numbers)}[claim.over]
            passed = value is not None and compare(measured, claim.op, value, claim.rel, claim.abs)
    if isinstance(measured, float):
        measured = float(f"{measured:.6g}")
    expected = expected_text(claim, value_text)
    return ClaimResult(claim.claim, claim.metric, measured, expected, bool(passed), claim.figure)

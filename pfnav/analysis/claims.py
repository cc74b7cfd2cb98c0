"""Claims: ``expect:`` entries evaluated against measured metrics (never against hand-typed results)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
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


def expected_text(claim) -> str:
    text = f"{SYMBOL[claim.op]} {claim.value}"
    if claim.op == "approx":
        text += f" (rel {claim.rel:g}, abs {claim.abs:g})"
    if claim.over:
        text = f"{claim.over}: {text}" if claim.over in ("all", "any") else f"{claim.over} {text}"
    return text


def evaluate(claim, metrics: dict, points: list[dict] | None = None) -> ClaimResult:
    """One claim against run metrics, or against every sweep point when ``claim.over`` is set."""
    if claim.over is None:
        measured = lookup(metrics, claim.metric)
        passed = compare(measured, claim.op, claim.value, claim.rel, claim.abs)
    else:
        values = [lookup(p, claim.metric) for p in (points or [])]
        if claim.over in ("all", "any"):
            checks = [compare(v, claim.op, claim.value, claim.rel, claim.abs) for v in values]
            passed = bool(checks) and (all(checks) if claim.over == "all" else any(checks))
            measured = f"{sum(checks)}/{len(checks)} points"
        else:
            numbers = [float(v) for v in values if v is not None]
            if len(numbers) < len(values) or not numbers:
                measured = None
            else:
                measured = {"mean": sum(numbers) / len(numbers), "min": min(numbers), "max": max(numbers)}[claim.over]
            passed = compare(measured, claim.op, claim.value, claim.rel, claim.abs)
    if isinstance(measured, float):
        measured = float(f"{measured:.6g}")
    return ClaimResult(claim.claim, claim.metric, measured, expected_text(claim), bool(passed), claim.figure)

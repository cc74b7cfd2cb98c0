"""Results for CI: ``summary.json`` (one per check) and JUnit XML (one test case per claim, a failed run as
an error case), both from the runs' outcomes, never from anything typed by hand."""

from __future__ import annotations

import json
import time
import xml.etree.ElementTree as ET
from pathlib import Path

from pfnav.analysis.claims import summarise
from pfnav.output import write_text_atomic


def run_status(outcome) -> str:
    """``failed`` (exit 3: its integration or every sweep point), ``partial`` (some sweep points failed) or
    ``ok``."""
    return "failed" if outcome.failure else "partial" if outcome.partial_failure else "ok"


def summary(outcomes, command: str, target: str, exit_code: int) -> dict:
    """Everything a CI job needs in one record: counts by kind, each run's status and claims."""
    from pfnav.plugins import imported_plugins, pfnav_state, plugin_state

    claims = [c for o in outcomes for c in o.claims]
    counts = summarise(claims)
    counts.update({"claims": len(claims), "claims_failed": sum(not c.passed for c in claims),
                   "runs": len(outcomes), "runs_failed": sum(bool(o.failure) for o in outcomes)})
    return {
        "command": command, "target": target, "exit_code": exit_code,
        "created": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "pfnav": pfnav_state(), "plugins": [plugin_state(p) for p in imported_plugins()],
        "counts": counts,
        "runs": [{"name": o.name, "run_dir": str(o.run_dir), "paper": getattr(o.spec, "paper", None),
                  "status": run_status(o), "failure": o.failure, "warning": o.partial_failure,
                  "claims": [c.as_dict() for c in o.claims]} for o in outcomes],
    }


def write_summary(path: Path, record: dict) -> Path:
    write_text_atomic(Path(path), json.dumps(record, indent=2, sort_keys=False, default=str) + "\n")
    return Path(path)


def junit_xml(outcomes, suite_name: str = "pfnav") -> str:
    """JUnit XML: a ``testsuite`` per run, a ``testcase`` per claim (kind, quote, metric, measured,
    expected as ``properties``; a failed claim a ``failure``), and a failed run as an ``error`` case."""
    root = ET.Element("testsuites", name=suite_name)
    totals = {"tests": 0, "failures": 0, "errors": 0}
    for outcome in outcomes:
        suite = ET.SubElement(root, "testsuite", name=outcome.name)
        counts = {"tests": 0, "failures": 0, "errors": 0}
        if outcome.failure:
            case = ET.SubElement(suite, "testcase", classname=outcome.name, name="run")
            ET.SubElement(case, "error", message=_line(outcome.failure), type="RunFailed").text = (
                f"run {outcome.name} failed: {outcome.failure}\nits results are in {outcome.run_dir}")
            counts["tests"] += 1
            counts["errors"] += 1
        for claim in outcome.claims:
            case = ET.SubElement(suite, "testcase", classname=outcome.name, name=claim.claim)
            properties = ET.SubElement(case, "properties")
            for key in ("kind", "quote", "metric", "measured", "expected", "figure", "note"):
                value = getattr(claim, key)
                if value is not None:
                    ET.SubElement(properties, "property", name=key, value=_line(value))
            counts["tests"] += 1
            if not claim.passed:
                counts["failures"] += 1
                ET.SubElement(case, "failure", message=_line(f"{claim.metric} = {claim.measured}; expected "
                                                             f"{claim.expected}"), type=claim.kind or "claim")
        if outcome.partial_failure:
            ET.SubElement(suite, "system-err").text = outcome.partial_failure
        for key, value in counts.items():
            suite.set(key, str(value))
            totals[key] += value
    for key, value in totals.items():
        root.set(key, str(value))
    ET.indent(root)
    return '<?xml version="1.0" encoding="utf-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _line(value) -> str:
    return " ".join(str(value).split())


def write_junit(path: Path, outcomes) -> Path:
    path = Path(path)
    write_text_atomic(path, junit_xml(outcomes))
    return path

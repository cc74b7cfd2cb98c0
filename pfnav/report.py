"""results/REPORT.md: per paper, a summary of its claims by kind, each figure beside the paper's caption with a
verdict derived from its claims, the findings (paper statements not reproduced), and the claims table."""

from __future__ import annotations

import os
import re
from pathlib import Path

from pfnav.analysis.claims import figure_verdict, summarise
from pfnav.figures.base import paper_figures_dir
from pfnav.output import write_text_atomic


def _cell(value) -> str:
    return str(value).replace("|", "\\|").replace("\n", " ")


def _natural(text: str) -> list:
    """Sort key that puts fig2 before fig10."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]


RESULT = {
    ("paper", True): "reproduced", ("paper", False): "**NOT REPRODUCED**",
    ("finding", True): "finding (not reproduced, as recorded)", ("finding", False): "**FINDING CHANGED**",
    ("check", True): "check ok", ("check", False): "**CHECK FAILED**",
    (None, True): "pass (unaudited)", (None, False): "**FAIL** (unaudited)",
}


def _measured(note) -> str:
    """A finding's note after "Measured:", unless the note says "Measured ..." itself."""
    text = _cell(note)
    return text if text.lower().startswith("measured") else f"Measured: {text}"


def summary_line(claims) -> str:
    counts = summarise(claims)
    text = (f"paper statements reproduced {counts['paper_reproduced']}/{counts['paper_stated']} "
            f"({counts['findings']} not reproduced: findings); checks {counts['checks'] - counts['checks_failed']}"
            f"/{counts['checks']} ok")
    if counts["paper_failed"] or counts["findings_changed"]:
        text += f"; {counts['paper_failed']} paper claims failed, {counts['findings_changed']} findings changed"
    if counts["unaudited"]:
        text += f"; {counts['unaudited']} claims without a kind"
    return text


def _figure_rows(runs, out: Path) -> list[str]:
    claims_of: dict[str, list] = {}
    for outcome in runs:
        for c in outcome.claims:
            if c.figure:
                claims_of.setdefault(c.figure, []).append(c)
    lines = ["| figure | verdict | paper's caption |", "|---|---|---|"]
    figures = sorted(((f.id, f, o) for o in runs for f in o.spec.figures), key=lambda item: _natural(item[0]))
    for figure_id, figure, outcome in figures:
        image = paper_figures_dir(out, outcome.spec) / f"{figure_id}.png"
        claims = claims_of.get(figure_id, [])
        verdict = figure_verdict(claims)
        counted = [c for c in claims if c.kind in ("paper", "finding")]
        if counted:
            verdict += f" ({sum(c.reproduces for c in counted)}/{len(counted)} statements)"
        caption = f"**{figure_id}** (from `{outcome.name}`): {_cell(figure.caption or '(no caption)')}"
        cell = f'<img src="{os.path.relpath(image, out)}" width="520">' if image.exists() else \
            "(not drawn: its inputs were missing)"
        lines.append(f"| {cell} | {verdict} | {caption} |")
    return lines


def write_report(outcomes, out: Path) -> Path:
    out = Path(out)
    papers: dict[str, list] = {}
    for outcome in outcomes:
        papers.setdefault(outcome.spec.paper or outcome.name.split("/")[0], []).append(outcome)
    every = [c for o in outcomes for c in o.claims]
    lines = ["# pfnav reproduction report", "", f"All papers: {summary_line(every)}.", "",
             "Kinds: *paper* = a statement of the paper tested from simulated data (threshold from the paper or "
             "physics); *finding* = a paper statement this reproduction does not reproduce, the measured behaviour "
             "pinned as a regression guard; *check* = a sanity or construction property, not counted as "
             "reproduction.", ""]
    for paper, runs in papers.items():
        claims = [c for o in runs for c in o.claims]
        lines += [f"## {paper}", "", f"Summary: {summary_line(claims)}.", "", "### Figures", ""]
        lines += _figure_rows(runs, out)
        lines.append("")
        findings = [(o, c) for o in runs for c in o.claims if c.kind == "finding"]
        if findings:
            lines += ["### Not reproduced (findings)", ""]
            for outcome, c in findings:
                lines.append(f"- **{_cell(c.claim)}** (`{outcome.name}`{', ' + c.figure if c.figure else ''}). "
                             f"Paper: \"{_cell(c.quote)}\" {_measured(c.note)} "
                             f"(`{c.metric}` = {_cell(c.measured)}, pinned {_cell(c.expected)})")
            lines.append("")
        lines += ["### Claims", "", "| run | kind | claim | metric | measured | expected | result |"]
        lines.append("|---|---|---|---|---|---|---|")
        for outcome in runs:
            for c in outcome.claims:
                lines.append(
                    f"| {outcome.name} | {c.kind or '-'} | {_cell(c.claim)} | `{c.metric}` | {_cell(c.measured)} "
                    f"| {_cell(c.expected)} | {RESULT[(c.kind, c.passed)]} |"
                )
        lines.append("")
    path = out / "REPORT.md"
    write_text_atomic(path, "\n".join(lines))
    return path

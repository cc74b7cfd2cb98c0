"""results/REPORT.md: per paper, each figure beside the paper's caption, and the claims table."""

from __future__ import annotations

import os
from pathlib import Path

from pfnav.figures.base import paper_figures_dir
from pfnav.output import write_text_atomic


def _cell(value) -> str:
    return str(value).replace("|", "\\|").replace("\n", " ")


def write_report(outcomes, out: Path) -> Path:
    out = Path(out)
    papers: dict[str, list] = {}
    for outcome in outcomes:
        papers.setdefault(outcome.spec.paper or outcome.name.split("/")[0], []).append(outcome)
    lines = ["# pfnav reproduction report", ""]
    total = sum(len(o.claims) for o in outcomes)
    failed = sum(len(o.failed_claims) for o in outcomes)
    lines += [f"Claims: {total - failed} passed, {failed} failed.", ""]
    for paper, runs in papers.items():
        lines += [f"## {paper}", "", "### Figures", ""]
        for outcome in runs:
            figures_dir = paper_figures_dir(out, outcome.spec)
            for figure in outcome.spec.figures:
                image = figures_dir / f"{figure.id}.png"
                if not image.exists():
                    lines += [f"- **{figure.id}** (not drawn: its inputs were missing)", ""]
                    continue
                relative = os.path.relpath(image, out)
                lines += [
                    f"**{figure.id}** — from `{outcome.name}`. *Paper's caption:* {figure.caption or '(none)'}",
                    "",
                    f'<img src="{relative}" width="640">',
                    "",
                ]
        lines += ["### Claims", "", "| run | claim | metric | measured | expected | result |"]
        lines.append("|---|---|---|---|---|---|")
        for outcome in runs:
            for c in outcome.claims:
                verdict = "pass" if c.passed else "**FAIL**"
                lines.append(
                    f"| {outcome.name} | {_cell(c.claim)} | `{c.metric}` | {_cell(c.measured)} | {_cell(c.expected)} "
                    f"| {verdict} |"
                )
        lines.append("")
    path = out / "REPORT.md"
    write_text_atomic(path, "\n".join(lines))
    return path

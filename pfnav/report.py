"""results/REPORT.md: per paper, each figure beside the paper's caption, and the claims table."""

from __future__ import annotations

import os
import re
from pathlib import Path

from pfnav.figures.base import paper_figures_dir
from pfnav.output import write_text_atomic


def _cell(value) -> str:
    return str(value).replace("|", "\\|").replace("\n", " ")


def _natural(text: str) -> list:
    """Sort key that puts fig2 before fig10."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", text)]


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
        lines += [f"## {paper}", "", "### Figures", "", "| figure | paper's caption |", "|---|---|"]
        figures = sorted(((f.id, f, o) for o in runs for f in o.spec.figures), key=lambda item: _natural(item[0]))
        for figure_id, figure, outcome in figures:
            image = paper_figures_dir(out, outcome.spec) / f"{figure_id}.png"
            caption = f"**{figure_id}** (from `{outcome.name}`): {_cell(figure.caption or '(no caption)')}"
            if not image.exists():
                lines.append(f"| (not drawn: its inputs were missing) | {caption} |")
                continue
            lines.append(f'| <img src="{os.path.relpath(image, out)}" width="520"> | {caption} |')
        lines.append("")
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

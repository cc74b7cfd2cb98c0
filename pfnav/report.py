"""results/REPORT.md: per paper, a summary of its claims by kind, each figure beside the paper's caption with a
verdict derived from its claims, the findings (paper statements not reproduced), and the claims table."""

from __future__ import annotations

import os
import re
from pathlib import Path

from pfnav.analysis.claims import figure_verdict, summarise
from pfnav.figures.base import paper_figures_dir, paper_of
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
    return summary_text(summarise(claims))


def summary_text(counts: dict) -> str:
    """One line from :func:`~pfnav.analysis.claims.summarise`'s counts."""
    checks = f"checks {counts['checks'] - counts['checks_failed']}/{counts['checks']} ok"
    if not counts["paper_stated"] and not counts["findings"]:  # a user's own configs: no paper to reproduce
        text = checks
    else:
        text = (f"paper statements reproduced {counts['paper_reproduced']}/{counts['paper_stated']} "
                f"({counts['findings']} not reproduced: findings); {checks}")
    if counts["paper_failed"] or counts["findings_changed"]:
        text += f"; {counts['paper_failed']} paper claims failed, {counts['findings_changed']} findings changed"
    if counts["unaudited"]:
        text += f"; {counts['unaudited']} claims without a kind"
    return text


def _figure_rows(runs, out: Path, power: dict | None = None) -> list[str]:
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
        verdict = blind_verdict(figure_verdict(claims), (power or {}).get("figures", {}).get(figure_id, {}))
        counted = [c for c in claims if c.kind in ("paper", "finding")]
        if counted:
            verdict += f" ({sum(c.reproduces for c in counted)}/{len(counted)} statements)"
        caption = f"**{figure_id}** (from `{outcome.name}`): {_cell(figure.caption or '(no caption)')}"
        cell = f'<img src="{os.path.relpath(image, out)}" width="520">' if image.exists() else \
            "(not drawn: its inputs were missing)"
        lines.append(f"| {cell} | {verdict} | {caption} |")
    return lines


SECTION, COUNTS = "report_section.md", "report_counts.json"


def write_report(outcomes, out: Path) -> Path:
    """Write each reproduced paper's section (``OUT/<paper>/report_section.md`` and its claim counts), then
    ``OUT/REPORT.md`` from every paper section under OUT: reproducing papers one at a time into one OUT
    gives the report of all of them, each section saying when it was made."""
    import json
    import time

    from pfnav import __version__
    from pfnav.output import git_commit

    out = Path(out)
    papers: dict[str, list] = {}
    for outcome in outcomes:
        papers.setdefault(paper_of(outcome.spec), []).append(outcome)
    stamp = {"written": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "pfnav": __version__,
             "commit": git_commit()}
    for paper, runs in papers.items():
        counts = summarise([c for o in runs for c in o.claims])
        write_text_atomic(out / paper / SECTION, "\n".join(_paper_section(paper, runs, out, counts)))
        write_text_atomic(out / paper / COUNTS, json.dumps({**stamp, "counts": counts}, indent=2))
    sections = []
    for section in sorted(out.glob(f"*/{SECTION}"), key=lambda p: _natural(p.parent.name)):
        try:
            record = json.loads((section.parent / COUNTS).read_text())
            sections.append((section.read_text(), record))
        except (OSError, ValueError, KeyError):  # a section without its counts is not reported
            continue
    totals = {key: sum(r["counts"][key] for _, r in sections) for key in summarise([])}
    lines = ["# pfnav reproduction report", "", f"All papers: {summary_text(totals)}.", "",
             "Kinds: *paper* = a statement of the paper tested from simulated data (threshold from the paper or "
             "physics); *finding* = a paper statement this reproduction does not reproduce, the measured behaviour "
             "pinned as a regression guard; *check* = a sanity or construction property, not counted as "
             "reproduction.", ""]
    for text, record in sections:
        head, _, rest = text.partition("\n")
        commit = f", commit {record['commit'][:12]}" if record.get("commit") else ""
        lines += [head, "", f"Reproduced {record['written']} (pfnav {record['pfnav']}{commit}).", rest, ""]
    path = out / "REPORT.md"
    write_text_atomic(path, "\n".join(lines))
    return path


def blind_verdict(verdict: str, figure_power: dict) -> str:
    """A figure's verdict beside the ablations it is blind to (``pfnav power``): an ingredient that no
    `paper` claim kills keeps "reproduced" from being plain ("reproduced; blind to X")."""
    blind = figure_power.get("blind_to") or []
    if not blind or verdict not in ("reproduced", "partly"):
        return verdict
    return f"{verdict}; blind to {', '.join(blind)}"


def _power_section(power: dict) -> list[str]:
    """The kill matrix: each declared ablation, the claims it kills by kind, and the blind spots."""
    mode = ("the `--quick` plan (the cheapest config, then one per figure until a `paper` claim kills it)"
            if power["mode"] == "quick" else "every config")
    lines = ["### Ablations (kill matrix, `pfnav power`)", "",
             f"Each declared ablation switched on in {mode} that uses its component (power.json, "
             f"{power['written']}). Killed = passes unablated, fails ablated.", "",
             "| ablation | what it breaks | runs | paper | check | finding | status |", "|---|---|---|---|---|---|---|"]
    for entry in power["ablations"]:
        kills = entry["kills"]
        runs = ", ".join(f"`{r}`" for r in entry["runs"])
        status = entry["status"] if entry["kills"]["paper"] else f"**{entry['status']}**"
        if entry["errors"]:
            status += f" ({len(entry['errors'])} run error{'s' if len(entry['errors']) > 1 else ''})"
        lines.append(f"| `{entry['ablation']}` | {_cell(entry['description'])} | {runs} | {kills['paper']} | "
                     f"{kills['check']} | {kills['finding']} | {status} |")
    lines.append("")
    blind = power.get("blind_spots") or []
    lines += [f"Blind spots (no `paper` claim kills them): {', '.join(f'`{b}`' for b in blind) or 'none'}.", ""]
    return lines


def _paper_section(paper: str, runs, out: Path, counts: dict) -> list[str]:
    from pfnav.power import read_power

    power = read_power(out, paper)
    lines = [f"## {paper}", "", f"Summary: {summary_text(counts)}.", "", "### Figures", ""]
    lines += _figure_rows(runs, out, power)
    lines.append("")
    if power is not None:
        lines += _power_section(power)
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
    return lines

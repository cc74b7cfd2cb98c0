"""The ``pfnav`` command line. Heavy modules (numpy, scipy, matplotlib, pydantic) load inside commands."""

from __future__ import annotations

import errno
import os
import sys
from pathlib import Path
from typing import Annotated

import typer

EXIT_CODES = (
    "Exit codes: 0 ok; 1 a claim failed; 2 bad input (spec, option or path: one paragraph on stderr naming the "
    "file and the field); 3 a run failed (its integration, every point of a sweep, a write error such as a full "
    "disk, or an internal error: one line on stderr naming the log file that holds the details)."
)

app = typer.Typer(
    help="Reproduce, compare and sweep potential-field navigation experiments from YAML specs.\n\n" + EXIT_CODES,
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

OUT = typer.Option("--out", "-o", help="Output root; a run goes to OUT/<name>/.")
CONFIGS = typer.Option("--configs", help="Folder of per-paper config folders.")
WORKERS = typer.Option(help="Sweep worker processes (0: one per core).")
JOBS = typer.Option("--jobs", "-j", help="Configs run at once, each in its own process (0: one per core; 1: one "
                    "after the other in this process).")
MAX_WORKERS = 256


@app.callback()
def _main(
    engine: Annotated[str | None, typer.Option(
        "--engine", help="RK4 engine for every run of this command: compiled (jax), numpy (the reference) or auto "
                         "(compiled where every component traces; the default, or the spec's sim.engine).")] = None,
    plugins: Annotated[list[str], typer.Option(
        "--plugins", help="Enable plugin modules (comma-separated or repeated): a module name on the Python path, "
        "or the path of a .py file or package directory; also PFNAV_PLUGINS. Installed packages' "
        "`pfnav.components` entry points are always enabled. A spec's `plugins:` never imports anything.")] = [],  # noqa: B006
):
    """Options that apply to every command (given before it: ``pfnav --engine numpy run CONFIG``)."""
    if engine is not None:
        if engine not in ("auto", "compiled", "numpy"):
            _fail(f"--engine: expected auto, compiled or numpy, got {engine!r}")
        os.environ["PFNAV_ENGINE"] = engine  # read by every run, in this process and its workers
    from pfnav import plugins as plugin_registry

    given = plugin_registry.split_names(plugins)
    with _errors():
        plugin_registry.enabled()  # PFNAV_PLUGINS first
        plugin_registry.enable(given, "--plugins")


def _fail(message: str, code: int = 2):
    typer.echo(f"error: {' '.join(str(message).split())}", err=True)  # one paragraph, whatever the message
    raise typer.Exit(code)


def _check_processes(option: str, value: int, what: str) -> None:
    if not 0 <= value <= MAX_WORKERS:
        _fail(f"{option}: expected 0 (one per core) or a number of {what} up to {MAX_WORKERS}, got {value}")


def _check_workers(workers: int) -> None:
    _check_processes("--workers", workers, "worker processes")


def _check_jobs(jobs: int) -> None:
    _check_processes("--jobs", jobs, "configs to run at once")


class _errors:
    """Bad input -> one paragraph on stderr, exit 2. Any other error -> its traceback in a log file under
    ``log_root/logs/`` and one line naming it, exit 3; never a traceback on the terminal."""

    def __init__(self, log_root: Path = Path("results")):
        self.log_root = Path(log_root)

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        import click

        from pfnav.spec.errors import SpecError

        if isinstance(exc, SpecError):
            _fail(str(exc))
        if isinstance(exc, KeyboardInterrupt):
            _fail("interrupted; the run directory being written was discarded, earlier ones are unchanged", 130)
        if exc is None or not isinstance(exc, Exception) or isinstance(exc, (typer.Exit, click.exceptions.Exit,
                                                                              click.ClickException)):
            return False
        summary = " ".join(f"{type(exc).__name__}: {exc}".split())[:300]
        writing = (errno.ENOSPC, errno.EFBIG, errno.EDQUOT, errno.EIO, errno.EROFS)
        what = ("could not write the results" if isinstance(exc, OSError) and exc.errno in writing
                else "file error" if isinstance(exc, OSError)
                else "the compiled engine cannot run it (--engine auto runs such a system on numpy)"
                if type(exc).__name__ == "NotCompilable" else "internal error")
        _fail(f"{what} ({summary}); {self._write_log(kind, exc, tb)}", 3)

    def _write_log(self, kind, exc, tb) -> str:
        import tempfile
        import time
        import traceback

        text = "".join(traceback.format_exception(kind, exc, tb))
        name = f"pfnav-{time.strftime('%Y%m%dT%H%M%SZ', time.gmtime())}-{os.getpid()}.log"
        problems = []
        for folder in (self.log_root / "logs", Path(tempfile.gettempdir()) / "pfnav-logs"):
            try:
                folder.mkdir(parents=True, exist_ok=True)
                (folder / name).write_text(" ".join(sys.argv) + "\n\n" + text)
                return f"the traceback is in {folder / name}"
            except OSError as problem:
                problems.append(f"{folder}: {problem.strerror}")
        return f"the traceback could not be saved ({'; '.join(problems)})"


class _interrupts:
    """An interrupted sweep (Ctrl-C 130, SIGTERM 143) exits at once: the runner has stopped the workers and
    kept the journal; :func:`main` then leaves the process without the interpreter's teardown."""

    def __enter__(self):
        return self

    def __exit__(self, kind, exc, tb):
        from pfnav.runner import RunInterrupted

        if isinstance(exc, KeyboardInterrupt):  # outside a sweep: nothing to keep
            typer.echo("interrupted", err=True)
            exc = RunInterrupted(130)
        if isinstance(exc, RunInterrupted):
            raise typer.Exit(exc.code)
        return False


def _configs_for(target: str, configs: Path) -> list[Path]:
    """The runnable configs of a paper (or of every paper, or one file); files starting with _ are bases."""
    from pfnav.spec.errors import SpecError

    candidate = Path(target)
    if candidate.suffix in (".yaml", ".yml"):
        if not candidate.exists():
            raise SpecError(target, "no such config file")
        return [candidate]
    if not configs.is_dir():
        raise SpecError(str(configs), "no configs folder here (run from the project root or pass --configs)")
    papers = sorted(p for p in configs.iterdir() if p.is_dir()) if target == "all" else [configs / target]
    if not papers[0].is_dir() if papers else True:
        import difflib

        names = sorted(p.name for p in configs.iterdir() if p.is_dir())
        close = difflib.get_close_matches(Path(target).name, names, n=1)
        hint = f"; did you mean {close[0]!r}?" if close else ""
        raise SpecError(target, f"unknown paper{hint} (configs exist for: {', '.join(names)}; or use `all`, or "
                        f"give a config file)")
    return [f for paper in papers for f in sorted(paper.glob("*.yaml")) if not f.name.startswith("_")]


@app.command()
def run(
    config: Annotated[Path, typer.Argument(help="Experiment spec (YAML).")],
    set_: Annotated[list[str], typer.Option("--set", help="Override a field: a.b[1].c=VALUE (YAML).")] = [],  # noqa: B006
    out: Annotated[Path, OUT] = Path("results"),
    workers: Annotated[int, WORKERS] = 0,
    backend: Annotated[str, typer.Option(help="Sweep backend: process or dask.")] = "process",
    force: Annotated[bool, typer.Option("--force", help="Replace a run directory pfnav created before.")] = False,
    resume: Annotated[bool, typer.Option("--resume", help="Reuse a finished run of the same spec; an "
                                         "interrupted sweep always resumes from its journal.")] = False,
):
    """Run one experiment (or sweep) and write its run directory.

    Exit 0 ok, 1 a claim failed, 2 bad input, 3 the run failed.
    """
    from pfnav.runner import run_config

    if backend not in ("process", "dask"):
        _fail(f"--backend: expected 'process' or 'dask', got {backend!r}")
    _check_workers(workers)
    with _interrupts(), _errors(out):
        outcome = run_config(config, set_, out, force, workers or None, backend, resume=resume)
    failed = _print_claims([outcome])
    if outcome.partial_failure:
        typer.echo(f"warning: {' '.join(outcome.partial_failure.split())}", err=True)
    if outcome.failure:
        _fail(f"run {outcome.name} failed: {outcome.failure}; its results are in {outcome.run_dir}", 3)
    typer.echo(f"wrote {outcome.run_dir}")
    if set_ and outcome.figures:
        typer.echo(f"note: a run with --set overrides keeps its figures in {outcome.run_dir / 'figures'} (the "
                   "paper's figures are not replaced)", err=True)
    raise typer.Exit(1 if failed else 0)


@app.command()
def validate(
    config: Annotated[Path, typer.Argument(help="Experiment spec (YAML).")],
    set_: Annotated[list[str], typer.Option("--set", help="Override a field: a.b[1].c=VALUE.")] = [],  # noqa: B006
):
    """Validate a spec as `run` would (fields, components, a sweep's paths and points), without running it:
    exit 0, or exit 2 with the reason."""
    from pfnav.runner import validate_config

    with _errors():
        summary = validate_config(config, set_)
    typer.echo(f"{config}: {summary}")


@app.command()
def check(
    target: Annotated[str, typer.Argument(help="A paper's short name, `all`, or a config file.")] = "all",
    out: Annotated[Path, OUT] = Path("results"),
    configs: Annotated[Path, CONFIGS] = Path("configs"),
    workers: Annotated[int, WORKERS] = 0,
    jobs: Annotated[int, JOBS] = 0,
    junit_xml: Annotated[Path | None, typer.Option("--junit-xml", help="Also write the claims as JUnit XML "
                                                   "(a test case per claim, a failed run as an error case).")] = None,
):
    """Run the configs of a paper and evaluate their claims; writes OUT/summary.json.

    Exit 0 ok, 1 a claim failed, 2 bad input, 3 a run failed.
    """
    _check_workers(workers)
    _check_jobs(jobs)
    outcomes = _run_all(target, out, configs, workers, draw=False, jobs=jobs)
    failed = _print_claims(outcomes)
    _write_ci_results(outcomes, "check", target, out, junit_xml, failed)
    _exit_for(outcomes, failed)


def _write_ci_results(outcomes, command: str, target: str, out: Path, junit_xml: Path | None, failed: int) -> None:
    """OUT/summary.json (and the JUnit XML file if asked) for CI, with the exit code the command returns."""
    from pfnav.ci import summary, write_junit, write_summary

    code = 3 if any(o.failure for o in outcomes) else 1 if failed else 0
    with _errors(out):
        path = write_summary(out / "summary.json", summary(outcomes, command, target, code))
        typer.echo(f"wrote {path}")
        if junit_xml is not None:
            typer.echo(f"wrote {write_junit(junit_xml, outcomes)}")


@app.command()
def claims(
    run_dir: Annotated[Path, typer.Argument(help="A run directory (a run or a sweep) pfnav wrote.")],
    config: Annotated[Path | None, typer.Option("--config", help="Take the claims from this spec (the rest "
                                                "of it must equal the run's); default: the run's config.yaml.")] = None,
    set_: Annotated[list[str], typer.Option("--set", help="Override a field of --config.")] = [],  # noqa: B006
    junit_xml: Annotated[Path | None, typer.Option("--junit-xml", help="Also write JUnit XML.")] = None,
):
    """Re-evaluate claims on a run's existing results, without simulating; rewrites its claims.json.

    Exit 0 ok, 1 a claim failed, 2 bad input.
    """
    from pfnav.recheck import recheck

    if set_ and config is None:
        _fail("--set: give --config SPEC too (the overrides apply to a spec's claims)")
    with _errors(run_dir.parent):
        outcome = recheck(run_dir, config, set_)
    failed = _print_claims([outcome])
    if junit_xml is not None:
        from pfnav.ci import write_junit

        with _errors(run_dir.parent):
            typer.echo(f"wrote {write_junit(junit_xml, [outcome])}")
    raise typer.Exit(1 if failed else 0)


@app.command()
def reproduce(
    target: Annotated[str, typer.Argument(help="A paper's short name, `all`, or a config file.")] = "all",
    out: Annotated[Path, OUT] = Path("results"),
    configs: Annotated[Path, CONFIGS] = Path("configs"),
    workers: Annotated[int, WORKERS] = 0,
    jobs: Annotated[int, JOBS] = 0,
    junit_xml: Annotated[Path | None, typer.Option("--junit-xml", help="Also write the claims as JUnit XML.")] = None,
):
    """Run every config of the paper(s), draw the figures and write OUT/REPORT.md and OUT/summary.json.

    Exit 0 ok, 1 a claim failed, 2 bad input, 3 a run failed.
    """
    from pfnav.report import write_report

    _check_workers(workers)
    _check_jobs(jobs)
    outcomes = _run_all(target, out, configs, workers, draw=True, jobs=jobs)
    failed = _print_claims(outcomes)
    with _errors(out):
        report = write_report(outcomes, out)
    typer.echo(f"wrote {report}")
    _write_ci_results(outcomes, "reproduce", target, out, junit_xml, failed)
    _exit_for(outcomes, failed)


def _exit_for(outcomes, failed_claims: int):
    """Exit 3 if a run failed (naming each), else 1 if a claim failed, else 0."""
    broken = [o for o in outcomes if o.failure]
    for outcome in broken:
        typer.echo(f"error: run {outcome.name} failed: {' '.join(outcome.failure.split())}; its results are in "
                   f"{outcome.run_dir}", err=True)
    raise typer.Exit(3 if broken else 1 if failed_claims else 0)


def _run_all(target: str, out: Path, configs: Path, workers: int, draw: bool, jobs: int = 1) -> list:
    """Re-run every config of ``target`` into ``out`` (replacing old runs), ``jobs`` at once (0: one per
    core); figures after all runs, so that a figure can compare runs."""
    from pfnav.config_pool import run_configs
    from pfnav.figures.base import draw_figures
    from pfnav.runner import reevaluate_claims

    with _interrupts(), _errors(out):
        files = _configs_for(target, configs)
        outcomes = run_configs(files, out, workers or None, jobs, _config_done)
        for outcome in outcomes:
            reevaluate_claims(outcome, out)
        if draw:
            for outcome in outcomes:
                outcome.figures = draw_figures(outcome.spec, outcome.run_dir, out)
    return outcomes


@app.command()
def power(
    target: Annotated[str, typer.Argument(help="A paper's short name, `all`, or a config file.")] = "all",
    quick: Annotated[bool, typer.Option("--quick", help="Per ablation the cheapest config that uses its "
                                        "component, then one config per figure stated, stopping at the "
                                        "first `paper` kill (fits CI); default: every config.")] = False,
    strict: Annotated[bool, typer.Option("--strict", help="Exit 1 when an ablation is caught by no claim "
                                         "(neither a `paper` claim nor a `check`).")] = False,
    out: Annotated[Path, OUT] = Path("results"),
    configs: Annotated[Path, CONFIGS] = Path("configs"),
    workers: Annotated[int, WORKERS] = 0,
):
    """Run the paper's configs under each declared ablation of their components; write the kill matrix
    (ablation x claims that fail, by kind) to OUT/<paper>/power.json and REPORT.md, and list the blind spots
    (ablations no `paper` claim kills).

    Exit 0 ok (1 with --strict and an uncaught ablation), 2 bad input, 3 an internal error.
    """
    from pfnav.power import load_configs, refresh_report, run_power

    _check_workers(workers)
    with _interrupts(), _errors(out):
        files = _configs_for(target, configs)
        results = run_power(files, out, quick, workers or None)
        report = refresh_report(load_configs(files), out)
    uncaught = []
    for result in results:
        typer.echo(f"{result.paper} ({result.mode}): {len(result.entries)} ablations, "
                   f"{len(result.entries) - len(result.blind_spots)} killed by a paper claim; wrote "
                   f"{out / result.paper / 'power.json'}")
        for entry in result.entries:
            typer.echo(f"  {entry['ablation']:<40} paper {entry['kills']['paper']:>3}  check "
                       f"{entry['kills']['check']:>3}  finding {entry['kills']['finding']:>3}  {entry['status']}")
        uncaught += result.uncaught
    if report is not None:
        typer.echo(f"wrote {report}")
    if uncaught:
        typer.echo(f"warning: caught by no claim: {', '.join(uncaught)}", err=True)
    raise typer.Exit(1 if strict and uncaught else 0)


def _config_done(number: int, total: int, outcome, seconds: float) -> None:
    """One line on stderr per finished config (CI logs show progress). Not its claims: those comparing with
    another run are evaluated once every config has run (the claims table)."""
    state = "run FAILED" if outcome.failure else "ran, some sweep points failed" if outcome.partial_failure \
        else "ran"
    typer.echo(f"[{number}/{total}] {outcome.name}: {state} ({seconds:.1f} s)", err=True)


@app.command("list")
def list_components(
    what: Annotated[str, typer.Argument(help="components (default), metrics, or one kind (plant, term, ...).")]
    = "components",
):
    """Every registered component by kind, with a one-line description (and its package if a plugin's);
    `pfnav list metrics`: every metric a run writes, with its unit and meaning."""
    from pfnav.registry import KINDS, registered

    if what == "metrics":
        _list_metrics()
        return
    if what not in ("components", *KINDS):
        _fail(f"pfnav list: expected components, metrics or a kind ({', '.join(KINDS)}), got {what!r}")
    kinds = KINDS if what == "components" else (what,)

    with _errors():
        width = max(len(name) for kind in KINDS for name in registered(kind))
    for kind in kinds:
        typer.echo(f"{kind}:")
        for name, cls in registered(kind).items():
            typer.echo(f"  {name:<{width}}  {_from_plugin(cls)}{cls.description}")
            for ablation, what in cls.ablations.items():  # `ablate: [...]` on this component (issue 18)
                typer.echo(f"  {'':<{width}}    ablate {ablation}: {what}")


def _list_metrics() -> None:
    """The metrics reference (pfnav/analysis/metrics.py METRICS): name, then its unit and meaning."""
    import textwrap

    from pfnav.analysis.metrics import METRICS

    width = max(map(len, METRICS))
    for name, text in METRICS.items():
        lines = textwrap.wrap(text, 100 - width)
        typer.echo(f"{name:<{width}}  {lines[0]}")
        for line in lines[1:]:
            typer.echo(f"{'':<{width}}  {line}")
    typer.echo("Every run also records `status` (ok | failed) and `error`; claims name a metric by its dotted path.")


def _from_plugin(cls) -> str:
    """``[package] `` for a plugin's component (pfnav's own say nothing)."""
    from pfnav.plugins import package_of

    package = package_of(cls.__module__)
    return "" if package == "pfnav" else f"[{package}] "


@app.command()
def animate(
    run_dir: Annotated[Path, typer.Argument(help="A run directory (with config.yaml and timeseries.csv).")],
    output: Annotated[Path | None, typer.Option("--output", help="A .gif (default RUN_DIR/figures/"
                                                "animation.gif) or .mp4 (needs ffmpeg).")] = None,
    fps: Annotated[int, typer.Option(help="Frames per second.")] = 15,
    max_frames: Annotated[int, typer.Option(help="At most this many frames, evenly spaced.")] = 240,
    until: Annotated[float | None, typer.Option(help="Stop at this time in s (default: the whole run).")] = None,
):
    """Animate a planar-vehicle run: the robot (triangle), the moving obstacles and their security circles."""
    from pfnav.figures.animate import AnimationError, animate_run

    with _errors():  # anything unexpected: exit 3 with a log file, never a traceback
        try:
            path = animate_run(run_dir, output, fps=fps, max_frames=max_frames, until=until)
        except AnimationError as exc:
            _fail(str(exc))
    typer.echo(f"wrote {path}")


@app.command()
def schema():
    """JSON Schema of the experiment spec (for YAML editors)."""
    import json

    from pfnav.spec.model import experiment_model

    with _errors():
        document = experiment_model().model_json_schema()
    _mark_packages(document)
    _add_scene_entries(document)
    typer.echo(json.dumps(document, indent=2))


def _add_scene_entries(document: dict) -> None:
    """The entries expanded before validation (pfnav/obstacles/generated.py), so editors accept them: an
    obstacle `generate:` entry and the top-level `robot: {radius}`."""
    from pfnav.obstacles.generated import GenerateSpec

    generate = GenerateSpec.model_json_schema(ref_template="#/$defs/{model}")
    document.setdefault("$defs", {}).update(generate.pop("$defs", {}))
    document["$defs"]["GenerateSpec"] = generate
    obstacles = document["properties"]["obstacles"]
    obstacles["items"] = {"anyOf": [obstacles["items"], {
        "type": "object", "additionalProperties": False, "required": ["generate"],
        "properties": {"generate": {"$ref": "#/$defs/GenerateSpec"}},
        "description": "obstacles drawn from a seed, replaced by them before validation"}]}
    document["properties"]["robot"] = {
        "type": "object", "additionalProperties": False, "required": ["radius"],
        "properties": {"radius": {"type": "number", "exclusiveMinimum": 0}},
        "description": "the robot's footprint, a disc: every obstacle is grown by its radius [m]"}


def _mark_packages(document: dict) -> None:
    """Each component's definition in the schema says which package provides it (``x-pfnav-package``)."""
    from pfnav.plugins import package_of
    from pfnav.registry import KINDS, registered

    definitions = document.get("$defs", {})
    for kind in KINDS:
        for cls in registered(kind).values():
            if cls.__name__ in definitions:
                definitions[cls.__name__]["x-pfnav-package"] = package_of(cls.__module__)


def _print_claims(outcomes) -> int:
    """The claims table with each claim's kind, a failed run as a row of its own; returns the number of failed
    claims (of any kind: a failed check or a changed finding fails CI too). Run names are never cut."""
    from rich.console import Console
    from rich.table import Table

    from pfnav.report import summary_line

    table = Table(title="claims", show_lines=False)
    widest = max((len(o.name) for o in outcomes), default=3)
    table.add_column("run", no_wrap=True, min_width=widest)
    for column in ("kind", "claim", "metric", "measured", "expected", "result"):
        table.add_column(column, overflow="fold")
    failed = 0
    for outcome in outcomes:
        if outcome.failure:
            table.add_row(outcome.name, "-", "the run completes", "-", outcome.failure, "status ok", "[red]ERROR[/red]")
        for claim in outcome.claims:
            failed += not claim.passed
            verdict = "[green]pass[/green]" if claim.passed else "[red]FAIL[/red]"
            table.add_row(outcome.name, claim.kind or "-", claim.claim, claim.metric, str(claim.measured),
                          claim.expected, verdict)
    if table.row_count:
        Console(file=sys.stdout, width=max(160, widest + 100)).print(table)
        broken = sum(bool(o.failure) for o in outcomes)
        typer.echo(f"{table.row_count - failed - broken} passed, {failed} failed"
                   + (f", {broken} runs failed" if broken else ""))
        claims = [c for o in outcomes for c in o.claims]
        if any(c.kind in ("paper", "finding") for c in claims) or any(getattr(o.spec, "paper", None) for o in outcomes):
            typer.echo(summary_line(claims))
    return failed


def main() -> None:
    """The ``pfnav`` console script. An interrupted run (exit 130 or 143) leaves through ``os._exit``: the
    interpreter's teardown of scipy/pydantic/jax is slow, and CPython 3.11 kills itself with SIGINT at exit
    (status -2, not 130) when the Ctrl-C had landed inside an ``exec`` of a string (a dataclass being
    created during an import), even though the KeyboardInterrupt was handled."""
    try:
        app()
    except SystemExit as done:
        if done.code in (130, 143):
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(done.code)
        raise


if __name__ == "__main__":  # pragma: no cover
    main()

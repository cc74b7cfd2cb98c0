"""``pfnav power PAPER|all``: the kill matrix of a paper's declared ablations (issue 18).

Every component declares its ingredients as named ablations (``ablations`` on its spec class, switched on
with ``ablate: [name]``). For each ablation of each component type a paper's configs use, the configs that
use it are re-run with it switched on (the same override machinery as ``--set``: ``<path>.ablate=[...]`` on
every instance of that type) and their claims evaluated. A claim that passes unablated and fails ablated
*kills* the ablation. The matrix (ablation x killed claims, by kind) goes to ``OUT/<paper>/power.json`` and
to REPORT.md (:mod:`pfnav.report`).

- A blind spot is an ablation that no ``paper`` claim kills (one only a ``check`` kills is listed as caught
  by a check, still a blind spot of the paper's statements). A figure whose ingredients (the ablations of
  the components in the configs that hold its claims or draw it) include a blind spot is reported
  "reproduced; blind to X", never plain "reproduced".
- Cross-run claims (``value_from``, ``distance_from``) read the other run under the same ablation when it
  uses the ablated component, else its baseline: each ablation runs in its own output root
  ``OUT/power/<paper>/<type>.<ablation>/``, the baselines in ``OUT/power/baseline/``.
- ``quick``: per ablation the cheapest config using the component, then (until a `paper` claim kills it)
  per figure its users' `paper` claims state, the cheapest config stating it (cost = sweep points x steps
  ``t_final / dt``, its cross-run references included), then, while no claim has caught it, the other
  users. Every statement of the paper is tried on each ablation it could see, at one config per figure; a
  killed ablation stops at its first kill, and quick finds the same ablations uncaught as the full matrix,
  which runs every config and lists every kill.
"""

from __future__ import annotations

import json
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path

from pydantic import BaseModel

from pfnav.registry import ComponentSpec

POWER_JSON = "power.json"


@dataclass(frozen=True)
class Ablation:
    """One declared ablation of one component type: ``kind type.name``."""

    kind: str
    type: str
    name: str
    description: str

    @property
    def key(self) -> str:
        return f"{self.type}.{self.name}"


@dataclass
class Config:
    """A paper's config as power sees it: its file, validated spec, raw mapping and components."""

    path: Path
    spec: object
    raw: dict
    components: list[tuple[str, ComponentSpec]]  # (--set path, spec) of every component with ablations

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def paper(self) -> str:
        from pfnav.figures.base import paper_of

        return paper_of(self.spec)

    def ablations(self) -> list[Ablation]:
        found = {}
        for _, component in self.components:
            for name, text in type(component).ablations.items():
                found[(component.kind, component.type, name)] = Ablation(component.kind, component.type, name, text)
        return list(found.values())

    def uses(self, ablation: Ablation) -> bool:
        return any(c.type == ablation.type and c.kind == ablation.kind for _, c in self.components)

    def overrides(self, ablation: Ablation) -> list[str]:
        """``--set`` overrides switching ``ablation`` on in every instance of its component type."""
        from pfnav.spec.load import get_path

        result = []
        for path, component in self.components:
            if component.type != ablation.type or component.kind != ablation.kind:
                continue
            names = [*component.ablate, *([] if ablation.name in component.ablate else [ablation.name])]
            try:
                present = isinstance(get_path(self.raw, path), dict)
            except (KeyError, IndexError, TypeError):
                present = False
            if present:
                result.append(f"{path}.ablate={json.dumps(names)}")
            else:  # a defaulted component (an obstacle's static motion): write it whole
                whole = {**component.model_dump(mode="json"), "ablate": names}
                result.append(f"{path}={json.dumps(whole)}")
        return result

    def references(self) -> set[str]:
        """The runs this config's claims compare with (``value_from`` / ``distance_from``)."""
        refs = set()
        for claim in self.spec.expect:
            for ref in (claim.value_from, claim.distance_from):
                if ref is not None:
                    refs.add(ref.run)
        return refs

    def cost(self) -> float:
        """Points x steps (``t_final / dt``): the static estimate ``--quick`` ranks configs by."""
        sim = self.spec.sim
        points = 1
        if self.spec.sweep is not None:
            from pfnav.sweep.expand import expand_columns

            points = expand_columns(self.spec.sweep)[0]
        return points * sim.t_final / sim.dt


def components_of(node, path: str = "") -> list[tuple[str, ComponentSpec]]:
    """Every component (a :class:`ComponentSpec` that declares ablations) inside a validated spec, with
    the ``--set`` path that reaches it (``plant``, ``controller.terms[2]``, ``obstacles[0].motion``, and
    components nested in others, e.g. an analysis's heading law). Figures are not ingredients."""
    found = []
    if isinstance(node, ComponentSpec) and node.kind != "figure" and type(node).ablations:
        found.append((path, node))
    if isinstance(node, BaseModel):
        for name in type(node).model_fields:
            found += components_of(getattr(node, name), f"{path}.{name}" if path else name)
    elif isinstance(node, (list, tuple)):
        for i, item in enumerate(node):
            found += components_of(item, f"{path}[{i}]")
    return found


def load_configs(files: list[Path]) -> list[Config]:
    from pfnav.spec.load import load_raw
    from pfnav.spec.model import validate_spec

    configs = []
    for path in files:
        raw, _ = load_raw(path)
        spec = validate_spec(raw, str(path))
        configs.append(Config(Path(path), spec, raw, components_of(spec)))
    return configs


def _closure(chosen: list[Config], by_name: dict[str, Config]) -> list[Config]:
    """``chosen`` and the configs their cross-run claims read, references first (they run before)."""
    ordered: list[Config] = []

    def visit(config: Config, seen: tuple = ()):
        if config in ordered or config.name in seen:
            return
        for ref in sorted(config.references()):
            if ref in by_name:
                visit(by_name[ref], (*seen, config.name))
        ordered.append(config)

    for config in chosen:
        visit(config)
    return ordered


@dataclass
class Stage:
    """Configs an ablation runs together (references first); ``last_resort``: quick mode's other users, run
    only while no claim has caught the ablation."""

    configs: list[Config]
    last_resort: bool = False


def plan(configs: list[Config], quick: bool) -> dict[Ablation, list[Stage]]:
    """Per ablation, the stages of configs it runs (each with its references). Full: one stage, every config
    that uses the component. Quick: the cheapest config that uses it (a physics check is often the cheapest,
    and kills plant terms), then per figure that the users' `paper` claims are about, the cheapest config
    stating it, in order of cost, then (a last stage) the other users; ``paper_power`` stops at the first
    stage whose `paper` claims kill it, and runs the last only for an ablation no claim has caught yet, so
    that quick and full find the same ablations uncaught."""
    by_name = {c.name: c for c in configs}
    ablations = sorted({a for c in configs for a in c.ablations()}, key=lambda a: (a.kind, a.key))
    runs = {}
    for ablation in ablations:
        users = [c for c in configs if c.uses(ablation)]
        if not quick:
            runs[ablation] = [Stage(_closure(users, by_name))]
            continue
        ranked = sorted(users, key=lambda c: (sum(x.cost() for x in _closure([c], by_name)), c.name))
        stages = [ranked[0]]
        for config in ranked:
            if config not in stages and _stated_figures(config) - {f for c in stages for f in _stated_figures(c)}:
                stages.append(config)  # the cheapest config stating a figure no earlier stage states
        rest = [c for c in ranked if c not in stages]
        runs[ablation] = [Stage(_closure([c], by_name)) for c in stages] + ([Stage(_closure(rest, by_name), True)]
                                                                            if rest else [])
    return runs


def _stated_figures(config: Config) -> set[str]:
    """The figures (for a claim without one: the config) that ``config``'s `paper` claims are about."""
    return {claim.figure or config.name for claim in config.spec.expect if claim.kind == "paper"}


def _claim_key(outcome, index: int, claim) -> tuple:
    return outcome.name, index, claim.claim


def _run_set(configs: list[Config], root: Path, overrides_of, baseline_root: Path | None, workers: int) -> dict:
    """Run ``configs`` (references first) into ``root``; a referenced run not run here is read from
    ``baseline_root`` (its metrics and sweep table copied in). Returns ``name -> outcome``."""
    from pfnav.runner import reevaluate_claims, run_config
    from pfnav.spec.errors import SpecError

    outcomes = {}
    names = {c.name for c in configs}
    for config in configs:
        copied = root / config.name
        if copied.is_dir() and not (copied / "manifest.json").exists():  # a reference copied by an earlier plan
            shutil.rmtree(copied)
        for ref in config.references() - names:
            if not (root / ref / "manifest.json").exists():  # an earlier stage's run under this ablation stays
                _copy_reference(baseline_root, root, ref)
    for config in configs:
        try:
            outcomes[config.name] = run_config(config.path, overrides_of(config), out=root, force=True,
                                               workers=workers, progress=False, draw=False)
        except SpecError as exc:  # e.g. an ablation that cannot be built with this config's other fields
            outcomes[config.name] = exc
    for outcome in outcomes.values():
        if not isinstance(outcome, Exception):
            reevaluate_claims(outcome, root)
    return outcomes


def _copy_reference(source: Path | None, root: Path, run: str) -> None:
    if source is None or not (source / run).is_dir():
        return
    target = root / run
    target.mkdir(parents=True, exist_ok=True)
    for name in ("metrics.json", "sweep.csv"):
        if (source / run / name).exists():
            shutil.copyfile(source / run / name, target / name)


@dataclass
class PaperPower:
    paper: str
    mode: str
    entries: list[dict] = field(default_factory=list)
    figures: dict[str, dict] = field(default_factory=dict)

    @property
    def blind_spots(self) -> list[str]:
        return [e["ablation"] for e in self.entries if not e["kills"]["paper"]]

    @property
    def uncaught(self) -> list[str]:
        return [e["ablation"] for e in self.entries if not e["kills"]["paper"] and not e["kills"]["check"]]

    def as_dict(self) -> dict:
        from pfnav import __version__
        from pfnav.output import git_commit

        return {"paper": self.paper, "mode": self.mode, "written": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                "pfnav": __version__, "commit": git_commit(), "ablations": self.entries,
                "blind_spots": self.blind_spots, "uncaught": self.uncaught, "figures": self.figures}


def status_of(kills: dict) -> str:
    if kills["paper"]:
        return "killed"
    return "blind spot (caught by a check only)" if kills["check"] else "blind spot (nothing fails)"


def paper_power(paper: str, configs: list[Config], out: Path, quick: bool, workers: int) -> PaperPower:
    """Run the baseline and every ablation of one paper's configs; the kill matrix. A baseline is run when a
    stage first needs it (quick mode stops most ablations at their first stage)."""
    by_name = {c.name: c for c in configs}
    base_root = out / "power" / "baseline"
    passed: dict = {}
    done: set[str] = set()

    def baseline(stage: list[Config]) -> None:
        todo = [c for c in _closure(stage, by_name) if c.name not in done]
        for outcome in _run_set(todo, base_root, lambda c: [], None, workers).values():
            if isinstance(outcome, Exception):
                raise outcome  # a paper config that does not load: bad input, whatever the ablation
            passed.update({_claim_key(outcome, i, c): c for i, c in enumerate(outcome.claims) if c.passed})
        done.update(c.name for c in todo)

    result = PaperPower(paper, "quick" if quick else "full")
    for ablation, stages in plan(configs, quick).items():
        root = out / "power" / paper / ablation.key
        killed, errors, failed, tried = [], [], [], []
        for stage in stages:
            if stage.last_resort and any(k["kind"] == "check" for k in killed):
                break  # caught by a physics check, and no config left states a figure: nothing more to learn
            baseline(stage.configs)
            # the stage's references that do not use it are read from their baselines
            users = [c for c in stage.configs if c.uses(ablation) and c.name not in tried]
            tried += [c.name for c in users]
            outcomes = _run_set(users, root, lambda c, a=ablation: c.overrides(a), base_root, workers)
            for config in users:
                outcome = outcomes[config.name]
                if isinstance(outcome, Exception):
                    errors.append({"run": config.name, "error": " ".join(str(outcome).split())})
                    continue
                if outcome.failure:  # e.g. diverged: its claims fail, so it kills (not an error of power's)
                    failed.append({"run": config.name, "failure": outcome.failure})
                for i, claim in enumerate(outcome.claims):
                    before = passed.get(_claim_key(outcome, i, claim))
                    if before is not None and not claim.passed:
                        killed.append({"run": config.name, "kind": claim.kind, "claim": claim.claim,
                                       "metric": claim.metric, "figure": claim.figure, "measured": claim.measured,
                                       "baseline": before.measured, "expected": claim.expected})
            if any(k["kind"] == "paper" for k in killed):
                break
        kills = {kind: sum(k["kind"] == kind for k in killed) for kind in ("paper", "check", "finding")}
        result.entries.append({
            "ablation": ablation.key, "kind": ablation.kind, "component": ablation.type, "name": ablation.name,
            "description": ablation.description, "runs": tried,
            "kills": kills, "status": status_of(kills), "killed": killed, "errors": errors, "failed_runs": failed})
    result.figures = figure_ingredients(configs, result.blind_spots)
    return result


def figure_ingredients(configs: list[Config], blind: list[str]) -> dict[str, dict]:
    """Per figure id: the ablations of the components of the configs that draw it or hold its claims, and
    which of them are blind spots."""
    figures: dict[str, set] = {}
    for config in configs:
        ids = {f.id for f in config.spec.figures} | {c.figure for c in config.spec.expect if c.figure}
        for figure in ids:
            figures.setdefault(figure, set()).update(a.key for a in config.ablations())
    return {fig: {"ingredients": sorted(keys), "blind_to": sorted(k for k in keys if k in blind)}
            for fig, keys in sorted(figures.items())}


def run_power(files: list[Path], out: Path, quick: bool = False, workers: int | None = None) -> list[PaperPower]:
    """The kill matrix of every paper among ``files``; writes ``OUT/<paper>/power.json`` for each."""
    from pfnav.output import prepare_out, write_json

    out = prepare_out(Path(out))
    configs = load_configs(files)
    papers: dict[str, list[Config]] = {}
    for config in configs:
        papers.setdefault(config.paper, []).append(config)
    results = []
    for paper, group in papers.items():
        power = paper_power(paper, group, out, quick, workers or 1)
        (out / paper).mkdir(parents=True, exist_ok=True)
        write_json(out / paper / POWER_JSON, power.as_dict())
        results.append(power)
    return results


def read_power(out: Path, paper: str) -> dict | None:
    """``OUT/<paper>/power.json``, or None when ``pfnav power`` has not run there (or it is unreadable)."""
    try:
        return json.loads((Path(out) / paper / POWER_JSON).read_text())
    except (OSError, ValueError):
        return None


def refresh_report(configs: list[Config], out: Path) -> Path | None:
    """Rewrite REPORT.md with the new kill matrix when every config of the paper(s) has a run directory
    under ``out`` (``pfnav reproduce`` wrote them): their specs and claims are read back from the run
    directories. Returns the report's path, or None when a run is missing (reproduce then picks power.json up)."""
    from pfnav.analysis.claims import ClaimResult
    from pfnav.report import write_report
    from pfnav.runner import RunOutcome
    from pfnav.spec.errors import SpecError
    from pfnav.spec.load import parse_yaml
    from pfnav.spec.model import validate_spec

    outcomes = []
    for config in configs:
        run_dir = Path(out) / config.name
        try:
            spec = validate_spec(parse_yaml((run_dir / "config.yaml").read_text()), str(run_dir / "config.yaml"))
            metrics = json.loads((run_dir / "metrics.json").read_text())
            claims = [ClaimResult(**c) for c in json.loads((run_dir / "claims.json").read_text())]
        except (OSError, ValueError, TypeError, SpecError):
            return None
        outcomes.append(RunOutcome(spec.name, run_dir, spec, metrics, None, claims))
    return write_report(outcomes, out)

"""`pfnav power`: a test-only control term declares two ablations; one is killed by a `paper` claim, the
other (a change no claim can see) is a blind spot, and REPORT.md says the figure is blind to it."""

import json
from typing import Literal

import numpy as np
import pytest
from typer.testing import CliRunner

from pfnav.control.base import Term, TermSpec
from pfnav.registry import _REGISTRY, register

TYPE = "test_power_pd"


class _PDSpec(TermSpec):
    """Test only: u = -kp x - kd x' on the 1-D point mass."""

    type: Literal["test_power_pd"] = "test_power_pd"
    kp: float = 1.0
    kd: float = 1.0
    ablations = {"damping": "drops -kd x' (the oscillator then never settles)",
                 "offset": "adds 1e-12 N to u (far below what any claim resolves)"}

    def build(self, batch=None, world=None):
        return _PD(self.label, self.kp, 0.0 if self.ablated("damping") else self.kd,
                   1e-12 if self.ablated("offset") else 0.0)


class _PD(Term):
    def __init__(self, name, kp, kd, offset):
        self.name, self.kp, self.kd, self.offset = name, kp, kd, offset

    def __call__(self, t, state):
        return -self.kp * state[:, :1] - self.kd * state[:, 1:2] + self.offset


@pytest.fixture
def test_term():
    """Registers the test-only term for one test (then removes it: the registry must equal the source index)."""
    from pfnav.spec.model import experiment_model

    register("term", TYPE)(_PDSpec)
    experiment_model.cache_clear()
    yield _PDSpec
    _REGISTRY["term"].pop(TYPE, None)
    experiment_model.cache_clear()


CONFIG = """paper: toy
plant: {{type: point_mass_1d}}
controller: {{goal: [0.0], terms: [{{type: test_power_pd, name: pd}}]}}
initial: {{x: 1.0, v: 0.0}}
sim: {{t_final: {t_final}, dt: 0.01, record_dt: 0.05}}
figures: [{{type: response_phase, id: {figure}}}]
expect:
  - {{kind: paper, metric: final_goal_error, op: le, value: 0.01, figure: {figure}, claim: "settles at 0",
     quote: "the PD drives the mass to 0"}}
  - {{kind: check, metric: state_max.x, op: le, value: 1.0, claim: "never beyond the start"}}
"""


@pytest.fixture
def papers(tmp_path, test_term):
    """configs/toy/: a long (expensive) and a short (cheap) run of the same term."""
    folder = tmp_path / "configs" / "toy"
    folder.mkdir(parents=True)
    (folder / "long.yaml").write_text(CONFIG.format(t_final=30.0, figure="fig1"))
    (folder / "short.yaml").write_text(CONFIG.format(t_final=15.0, figure="fig2"))
    return tmp_path / "configs"


def _entries(power):
    """The test term's entries (the toy configs' plant, point_mass_1d, declares ablations of its own)."""
    return {e["ablation"]: e for e in power.entries if e["ablation"].startswith(f"{TYPE}.")}


def _mine(names):
    return [n for n in names if n.startswith(f"{TYPE}.")]


def test_kill_matrix_finds_the_killed_ablation_and_the_blind_spot(papers, tmp_path):
    from pfnav.power import run_power

    [power] = run_power(sorted((papers / "toy").glob("*.yaml")), tmp_path / "out")
    entries = _entries(power)
    assert set(entries) == {f"{TYPE}.damping", f"{TYPE}.offset"}
    damping, offset = entries[f"{TYPE}.damping"], entries[f"{TYPE}.offset"]
    assert damping["runs"] == ["toy/long", "toy/short"]  # the full matrix: every config using the term
    assert damping["kills"] == {"paper": 2, "check": 0, "finding": 0}  # settles at 0, in both runs
    assert {k["claim"] for k in damping["killed"]} == {"settles at 0"}
    assert all(k["baseline"] < 0.01 < k["measured"] for k in damping["killed"])
    assert damping["status"] == "killed"
    assert offset["kills"] == {"paper": 0, "check": 0, "finding": 0}
    assert offset["status"] == "blind spot (nothing fails)"
    assert _mine(power.blind_spots) == [f"{TYPE}.offset"] == _mine(power.uncaught)
    figure = power.figures["fig1"]
    assert _mine(figure["ingredients"]) == [f"{TYPE}.damping", f"{TYPE}.offset"]
    assert _mine(figure["blind_to"]) == [f"{TYPE}.offset"]
    written = json.loads((tmp_path / "out" / "toy" / "power.json").read_text())
    assert _mine(written["blind_spots"]) == [f"{TYPE}.offset"] and written["mode"] == "full"
    # each ablation ran in its own root, with `ablate:` recorded in the resolved spec
    resolved = (tmp_path / "out" / "power" / "toy" / f"{TYPE}.damping" / "toy" / "long" / "config.yaml").read_text()
    assert "- damping" in resolved


def test_quick_stops_at_the_first_kill_and_tries_every_figure_on_a_blind_spot(papers, tmp_path):
    from pfnav.power import plan, run_power

    [power] = run_power(sorted((papers / "toy").glob("*.yaml")), tmp_path / "out", quick=True)
    entries = _entries(power)
    damping, offset = entries[f"{TYPE}.damping"], entries[f"{TYPE}.offset"]
    assert damping["runs"] == ["toy/short"]  # the cheapest config kills it: the more expensive one never runs
    assert damping["kills"]["paper"] == 1 and damping["status"] == "killed"
    assert offset["runs"] == ["toy/short", "toy/long"]  # nothing kills it: Fig 2's config, then Fig 1's
    assert offset["status"] == "blind spot (nothing fails)"
    assert not (tmp_path / "out" / "power" / "toy" / f"{TYPE}.damping" / "toy" / "long").exists()
    # a config that states only figures a cheaper one states runs last, only while nothing has caught it
    from pfnav.power import load_configs

    (papers / "toy" / "middle.yaml").write_text(CONFIG.format(t_final=20.0, figure="fig2"))
    configs = load_configs(sorted((papers / "toy").glob("*.yaml")))
    stages = {a.key: [([c.name for c in s.configs], s.last_resort) for s in group]
              for a, group in plan(configs, quick=True).items()}
    assert stages[f"{TYPE}.offset"] == [(["toy/short"], False), (["toy/long"], False), (["toy/middle"], True)]
    full = {a.key: [[c.name for c in s.configs] for s in group] for a, group in plan(configs, quick=False).items()}
    assert full[f"{TYPE}.offset"] == [["toy/long", "toy/middle", "toy/short"]]  # one stage: every config


def test_cli_writes_power_json_and_the_report_says_blind_to(papers, tmp_path, monkeypatch):
    from pfnav.cli import app

    out = tmp_path / "out"
    runner = CliRunner()
    reproduced = runner.invoke(app, ["reproduce", "toy", "--configs", str(papers), "--out", str(out)])
    assert reproduced.exit_code == 0, reproduced.output
    assert "| reproduced (1/1 statements) |" in (out / "REPORT.md").read_text()
    done = runner.invoke(app, ["power", "toy", "--configs", str(papers), "--out", str(out)])
    assert done.exit_code == 0, done.output
    assert "caught by no claim: test_power_pd.offset" in done.output
    report = (out / "REPORT.md").read_text()  # rewritten from the reproduced runs
    assert f"reproduced; blind to {TYPE}.offset (1/1 statements)" in report
    assert "### Ablations (kill matrix, `pfnav power`)" in report
    assert f"| `{TYPE}.damping` | drops -kd x' (the oscillator then never settles) | `toy/long`, `toy/short` | 2 | 0 " \
           "| 0 | killed |" in report
    strict = runner.invoke(app, ["power", "toy", "--quick", "--strict", "--configs", str(papers), "--out", str(out)])
    assert strict.exit_code == 1, strict.output


def test_overrides_reach_every_instance_and_defaulted_components(test_term):
    """Both terms of the type get the ablation (keeping an ablation already on); a component the YAML
    leaves to its default (an obstacle's static motion) is written whole."""
    from pfnav.power import Ablation, Config, components_of
    from pfnav.spec.model import validate_spec

    raw = {"name": "x", "plant": {"type": "point_mass_1d"}, "controller": {"goal": [0.0], "terms": [
        {"type": TYPE, "name": "a", "ablate": ["offset"]}, {"type": "pd_goal"}, {"type": TYPE, "name": "b"}]}}
    spec = validate_spec(raw, "x.yaml")
    config = Config(None, spec, raw, components_of(spec))
    assert [p for p, c in config.components if c.type == TYPE] == ["controller.terms[0]", "controller.terms[2]"]
    assert "plant" in [p for p, _ in config.components]  # point_mass_1d declares ablations too
    overrides = config.overrides(Ablation("term", TYPE, "damping", ""))
    assert overrides == ['controller.terms[0].ablate=["offset", "damping"]', 'controller.terms[2].ablate=["damping"]']
    missing = Config(None, spec, {"name": "x"}, components_of(spec)).overrides(Ablation("term", TYPE, "offset", ""))
    assert missing[1].startswith("controller.terms[2]={") and '"ablate": ["offset"]' in missing[1]
    assert np.isfinite(config.cost())


def test_a_cross_run_claim_reads_the_reference_baseline_when_the_reference_does_not_use_the_component(
        tmp_path, test_term):
    """compare.yaml's claim reads ref.yaml's metrics (`value_from`); ref.yaml has no test term, so under the
    ablation it is not re-run: the claim reads its baseline, and the ablated compare.yaml fails it."""
    from pfnav.power import run_power

    folder = tmp_path / "configs" / "toy"
    folder.mkdir(parents=True)
    common = "paper: toy\nplant: {type: point_mass_1d}\ninitial: {x: 1.0}\nsim: {t_final: 15.0, dt: 0.01}\n"
    (folder / "ref.yaml").write_text(common + "controller: {goal: [0.0], terms: [{type: pd_goal, kp: 1.0, kd: 1.0}]}\n")
    (folder / "compare.yaml").write_text(common + """controller: {goal: [0.0], terms: [{type: test_power_pd}]}
expect:
  - {kind: paper, metric: final_goal_error, op: le, value_from: {run: toy/ref, factor: 2.0},
     claim: "settles as the PD does", quote: "the same PD"}
""")
    [power] = run_power(sorted(folder.glob("*.yaml")), tmp_path / "out")
    damping = _entries(power)[f"{TYPE}.damping"]
    assert damping["runs"] == ["toy/compare"]
    assert [k["claim"] for k in damping["killed"]] == ["settles as the PD does"]
    copied = tmp_path / "out" / "power" / "toy" / f"{TYPE}.damping" / "toy" / "ref"
    assert (copied / "metrics.json").exists() and not (copied / "manifest.json").exists()

"""CI-native results: JUnit XML, summary.json, failed runs as rows, whole run names, no paper line without a
paper, and `pfnav claims RUN_DIR` re-evaluating claims on finished results."""

import json
import xml.etree.ElementTree as ET

from typer.testing import CliRunner

from pfnav.cli import app
from tests.specs import POINT_MASS

SPEC = POINT_MASS + """initial: {x: 1.0, v: 0.0}
sim: {t_final: 12.0, dt: 0.01}
expect:
  - {kind: check, metric: final_time, op: ge, value: 0.0, claim: "it ran", note: "a smoke check"}
  - {kind: check, metric: state_min.x, op: ge, value: 0.0, claim: "no overshoot", note: "kd 0.6 overshoots"}
"""
DIVERGING = SPEC.replace("kp: 1.0,", "kp: 1.0e+6,").replace("sim: {t_final: 12.0, dt: 0.01}",
                                                          "sim: {t_final: 10.0, dt: 0.1}")
LONG = "a_rather_long_experiment_name_that_a_narrow_table_would_cut"
SWEEP = POINT_MASS + """initial: {x: 1.0}
sim: {t_final: 10.0, dt: 0.01}
sweep:
  grid:
    initial.x: [0.5, 1.0, 2.0, 4.0]
    controller.terms[0].kp: [0.5, 1.0, 2.0]
expect:
  - {kind: check, metric: final_time, op: ge, value: 10.0, over: all, claim: "every point ran", note: "smoke"}
"""
NEW_CLAIM = """  - {kind: check, metric: final_goal_error, op: le, value: 0.05, over: rate, min_rate: 0.25,
     claim: "a quarter settles by 10 s", note: "added after the sweep"}
"""


def invoke(*args):
    return CliRunner().invoke(app, [str(a) for a in args])


def test_check_writes_junit_xml_and_summary_json_with_a_failed_run_as_an_error(tmp_path, write_yaml):
    write_yaml(f"configs/lab/{LONG}.yaml", SPEC)
    write_yaml("configs/lab/z_diverge.yaml", DIVERGING)
    junit = tmp_path / "reports" / "claims.xml"
    result = invoke("check", "lab", "--configs", tmp_path / "configs", "--out", tmp_path / "out",
                    "--junit-xml", junit)
    assert result.exit_code == 3, result.output
    assert f"lab/{LONG}" in result.stdout  # never cut, not even in non-terminal output
    assert "paper statements" not in result.stdout  # no paper here
    (error_row,) = [line for line in result.stdout.splitlines() if "lab/z_diverge" in line and "ERROR" in line]
    assert "the run completes" in error_row
    suites = {s.get("name"): s for s in ET.parse(junit).getroot().iter("testsuite")}
    good, bad = suites[f"lab/{LONG}"], suites["lab/z_diverge"]
    assert (good.get("tests"), good.get("failures"), good.get("errors")) == ("2", "1", "0")
    overshoot = [c for c in good.iter("testcase") if c.get("name") == "no overshoot"][0]
    properties = {p.get("name"): p.get("value") for p in overshoot.iter("property")}
    assert properties["kind"] == "check" and properties["metric"] == "state_min.x"
    assert float(properties["measured"]) < 0 and overshoot.find("failure") is not None
    (run_case,) = [c for c in bad.iter("testcase") if c.get("name") == "run"]
    assert "the integration failed" in run_case.find("error").get("message")
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["exit_code"] == 3 and summary["counts"]["runs_failed"] == 1
    written = [c for name in (LONG, "z_diverge") for c in json.loads((tmp_path / "out" / "lab" / name /
                                                                     "claims.json").read_text())]
    assert summary["counts"]["claims"] == len(written) == 4  # the diverged run's too
    assert summary["counts"]["claims_failed"] == sum(not c["passed"] for c in written)
    statuses = {r["name"]: r["status"] for r in summary["runs"]}
    assert statuses == {f"lab/{LONG}": "ok", "lab/z_diverge": "failed"}


def test_a_paper_quote_is_a_property_and_the_paper_line_is_printed(tmp_path, write_yaml):
    paper = "paper: demo\n" + SPEC.replace(
        'note: "a smoke check"}', 'quote: "the mass moves"}').replace("kind: check, metric: final_time",
                                                                      "kind: paper, metric: final_time")
    write_yaml("configs/demo/run.yaml", paper)
    junit = tmp_path / "claims.xml"
    result = invoke("check", "demo", "--configs", tmp_path / "configs", "--out", tmp_path / "out",
                    "--junit-xml", junit)
    assert result.exit_code == 1, result.output
    assert "paper statements reproduced 1/1" in result.stdout
    case = [c for c in ET.parse(junit).getroot().iter("testcase") if c.get("name") == "it ran"][0]
    assert {p.get("name"): p.get("value") for p in case.iter("property")}["quote"] == "the mass moves"


def test_claims_re_evaluates_a_finished_sweep_without_simulating(tmp_path, write_yaml, monkeypatch):
    config = write_yaml("sweep.yaml", SWEEP)
    out = tmp_path / "out"
    assert invoke("run", config, "--out", out, "--workers", 1).exit_code == 0
    extended = write_yaml("sweep2.yaml", SWEEP + NEW_CLAIM)
    fresh = invoke("run", extended, "--out", tmp_path / "fresh", "--workers", 1)  # the reference: a new run
    import pfnav.sweep.engine

    def no_simulation(*args, **kwargs):
        raise AssertionError("pfnav claims simulated")

    monkeypatch.setattr(pfnav.sweep.engine, "execute", no_simulation)
    result = invoke("claims", out / "sweep", "--config", extended)
    assert result.exit_code == 0, result.output
    rechecked = json.loads((out / "sweep" / "claims.json").read_text())
    assert rechecked == json.loads((tmp_path / "fresh" / "sweep2" / "claims.json").read_text())
    assert rechecked[1]["measured"].startswith("4/12 = 33%") and fresh.exit_code == 0
    # the run now holds these claims: a rerun of the extended spec with --resume has nothing to do
    resumed = invoke("run", extended, "--set", "name=sweep", "--out", out, "--resume")
    assert resumed.exit_code == 0 and "nothing to do" in resumed.stderr


def test_claims_refuses_a_spec_whose_results_would_differ(tmp_path, write_yaml):
    config = write_yaml("sweep.yaml", SWEEP)
    assert invoke("run", config, "--out", tmp_path / "out", "--workers", 1).exit_code == 0
    changed = write_yaml("changed.yaml", SWEEP.replace("t_final: 10.0", "t_final: 11.0") + NEW_CLAIM)
    result = invoke("claims", tmp_path / "out" / "sweep", "--config", changed)
    assert result.exit_code == 2
    assert "differs from the one that ran" in result.stderr and "in sim;" in result.stderr
    assert invoke("claims", tmp_path / "nowhere").exit_code == 2


def test_claims_on_a_single_run_reads_its_metrics(tmp_path, write_yaml):
    config = write_yaml("one.yaml", SPEC)
    out = tmp_path / "out"
    assert invoke("run", config, "--out", out).exit_code == 1  # "no overshoot" fails
    fixed = write_yaml("fixed.yaml", SPEC.replace("op: ge, value: 0.0, claim: \"no overshoot\"",
                                                  "op: ge, value: -0.5, claim: \"overshoot under 0.5\""))
    result = invoke("claims", out / "one", "--config", fixed, "--junit-xml", tmp_path / "j.xml")
    assert result.exit_code == 0, result.output
    claims = json.loads((out / "one" / "claims.json").read_text())
    assert [c["claim"] for c in claims] == ["it ran", "overshoot under 0.5"] and all(c["passed"] for c in claims)
    assert ET.parse(tmp_path / "j.xml").getroot().get("tests") == "2"

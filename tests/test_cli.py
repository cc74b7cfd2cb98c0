"""The CLI end to end on real files in a temp dir (typer's CliRunner)."""

import json

import pytest
from typer.testing import CliRunner

from pfnav.cli import app
from tests.specs import POINT_MASS, POSITION_PPC

runner = CliRunner()

SPEC = """
paper: demo
""" + POINT_MASS + "constraints:\n" + POSITION_PPC + """initial: {x: 1.0, v: 0.0}
sim: {t_final: 8.0, dt: 0.01, batch_size: 3}
figures:
  - {type: response_phase, id: figA, caption: "demo caption"}
expect:
  - {kind: check, metric: state_min.x, op: ge, value: 0.0, claim: "x stays >= 0"}
"""

SWEEP = SPEC.split("figures:")[0] + """
expect:
  - {kind: check, metric: ok, op: ge, value: 8, claim: "at least 8 points ran"}
sweep:
  grid:
    constraints[0].ppc.width: [0.1, 0.3, 0.6]
    controller.terms[0].kd: [0.4, 0.6]
  zip:
    initial.x: [1.0, 0.5]
"""


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_run_writes_a_complete_run_dir(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    result = invoke("run", config, "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    run_dir = tmp_path / "out" / "exp"
    for name in ("config.yaml", "timeseries.csv", "metrics.json", "manifest.json", "claims.json", "figures/figA.png"):
        assert (run_dir / name).exists(), name
    header = (run_dir / "timeseries.csv").read_text().splitlines()[0]
    assert header == "t,x,v,u_goal,u_ppc_x,u"
    metrics = json.loads((run_dir / "metrics.json").read_text())
    for key in ("final_time", "final_goal_error", "reached", "min_clearance", "collided", "max_constraint_violation",
                "path_length", "peak_control", "settling_time", "state_min", "state_max"):
        assert key in metrics
    manifest = json.loads((run_dir / "manifest.json").read_text())
    assert {"pfnav_version", "spec_hash", "seed", "git_commit", "packages", "wall_time_s"} <= set(manifest)
    assert manifest["overrides"] == []
    assert {"numpy", "jax", "jaxlib", "ml_dtypes"} <= set(manifest["packages"])  # what decides the bits
    assert manifest["engine"] in ("auto", "compiled", "numpy")
    assert (tmp_path / "out" / "demo" / "figures" / "figA.png").exists()


def test_a_run_with_overrides_never_replaces_the_papers_figures(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    assert invoke("run", config, "--out", tmp_path / "out").exit_code == 0
    shared = tmp_path / "out" / "demo" / "figures" / "figA.png"
    before = shared.read_bytes()
    result = invoke("run", config, "--out", tmp_path / "out", "--force", "--set", "controller.terms[0].kd=3.0")
    assert result.exit_code == 0, result.output
    assert shared.read_bytes() == before
    assert (tmp_path / "out" / "exp" / "figures" / "figA.png").read_bytes() != before  # the overridden run's own
    assert "paper's figures are not replaced" in result.stderr


def test_existing_run_dir_is_kept_unless_force(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    assert invoke("run", config, "--out", tmp_path).exit_code == 0
    before = (tmp_path / "exp" / "timeseries.csv").read_bytes()
    again = invoke("run", config, "--out", tmp_path, "--set", "sim.t_final=4")
    assert again.exit_code == 2 and "--force" in again.output
    assert (tmp_path / "exp" / "timeseries.csv").read_bytes() == before
    forced = invoke("run", config, "--out", tmp_path, "--set", "sim.t_final=4", "--force")
    assert forced.exit_code == 0
    assert (tmp_path / "exp" / "timeseries.csv").read_bytes() != before
    manifest = json.loads((tmp_path / "exp" / "manifest.json").read_text())
    assert manifest["overrides"] == ["sim.t_final=4"] and manifest["spec_files"] == [str(config.resolve())]


def test_bad_input_exits_2_without_traceback(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    result = invoke("run", config, "--out", tmp_path, "--set", "plant.mass=-2")
    assert result.exit_code == 2
    assert "plant.mass" in result.output and "Traceback" not in result.output
    assert not (tmp_path / "exp").exists()  # nothing half-written
    assert invoke("validate", write_yaml("bad.yaml", "plant: {type: nope}")).exit_code == 2
    assert invoke("validate", config).exit_code == 0
    assert invoke("run", tmp_path / "missing.yaml").exit_code == 2


def test_validate_makes_the_checks_of_run_without_running(tmp_path, write_yaml):
    """What `run` refuses with exit 2 before integrating, `validate` refuses too (components that cannot be
    built, a sweep path that does not resolve); a sweep point `run` would record failed is reported."""
    duplicate = SPEC.replace("terms: [", "terms: [{type: pd_goal, name: goal, kp: 1.0}, ", 1)
    assert duplicate != SPEC
    config = write_yaml("dup.yaml", duplicate)
    for command in (["validate", config], ["run", config, "--out", tmp_path / "out"]):
        result = invoke(*command)
        assert result.exit_code == 2 and "dup.yaml: the spec cannot be built: control terms need distinct names" \
            in result.output, result.output
    config = write_yaml("exp.yaml", SPEC)
    bad_path = invoke("validate", config, "--set", "sweep={grid: {plant.mas: [1, 2]}}")
    assert bad_path.exit_code == 2 and "`plant.mas`: unknown field; did you mean `mass`?" in bad_path.output
    points = invoke("validate", config, "--set", "sweep={grid: {plant.mass: [1, -2, 3]}}")
    assert points.exit_code == 0, points.output
    assert "a sweep of 3 points, of which 1 would fail (point 1:" in points.output
    assert "`plant.mass`: Input should be greater than 0" in points.output
    every = invoke("validate", config, "--set", "sweep={grid: {plant.mass: [-1, -2]}}")
    assert every.exit_code == 2 and "every point of the sweep would fail (point 0:" in every.output
    swept = invoke("validate", write_yaml("dup.yaml", duplicate), "--set", "sweep={grid: {plant.mass: [1, 2]}}")
    assert swept.exit_code == 2, swept.output  # run: exit 3, every point failed on the build
    assert "every point of the sweep would fail (point 0: the spec cannot be built: control terms need" \
        in " ".join(swept.output.split())
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_an_unknown_paper_names_the_known_ones(tmp_path):
    configs = tmp_path / "configs"
    (configs / "vector_potential").mkdir(parents=True)
    (configs / "tentacle").mkdir()
    for command in ("check", "reproduce"):
        result = invoke(command, "vector_potentail", "--configs", configs, "--out", tmp_path / "out")
        assert result.exit_code == 2, result.output
        assert "vector_potentail: unknown paper; did you mean 'vector_potential'? (configs exist for: tentacle, " \
            "vector_potential; or use `all`, or give a config file)" in " ".join(result.output.split())


def test_failed_claim_exits_1(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC.replace("value: 0.0, claim", "value: 0.5, claim"))
    result = invoke("run", config, "--out", tmp_path)
    assert result.exit_code == 1 and "FAIL" in result.output


def test_list_and_schema():
    listed = invoke("list")
    assert listed.exit_code == 0
    for name in ("point_mass_1d", "pd_goal", "position_bound", "velocity_bound", "circle", "static"):
        assert name in listed.output
    # a docstring's first paragraph wrapped over lines is listed whole, and long names keep the column
    assert "continuum hanging chain and the N-rod linearisation." in listed.output
    assert "  tentacle_gravity_compensation  Gravity compensation" in listed.output
    # each component's declared ablations, with what they break
    assert "ablate coriolis: eq 20 without the Coriolis term" in listed.output
    schema = invoke("schema")
    assert schema.exit_code == 0
    data = json.loads(schema.output)
    assert "plant" in data["properties"] and "sim" in data["properties"]


def test_animate_help_shows_the_unit_of_until():
    """Rich markup would swallow a literal ``[s]`` in a help text."""
    result = runner.invoke(app, ["animate", "--help"], terminal_width=200)
    assert result.exit_code == 0 and "Stop at this time in s" in result.output


@pytest.mark.parametrize("workers", [1, 2])
def test_sweep_is_bit_identical_whatever_the_workers(tmp_path, write_yaml, workers):
    config = write_yaml("sweep.yaml", SWEEP)
    reference = tmp_path / "ref"
    assert invoke("run", config, "--out", reference, "--workers", 1).exit_code == 0
    out = tmp_path / f"w{workers}"
    result = invoke("run", config, "--out", out, "--workers", workers)
    assert result.exit_code == 0, result.output
    rows = (out / "sweep" / "sweep.csv").read_text().splitlines()
    assert len(rows) == 1 + 3 * 2 * 2
    assert rows == (reference / "sweep" / "sweep.csv").read_text().splitlines()
    for index in range(12):
        a = (out / "sweep" / "runs" / str(index) / "timeseries.csv").read_bytes()
        assert a == (reference / "sweep" / "runs" / str(index) / "timeseries.csv").read_bytes()


def test_sweep_point_equals_single_run(tmp_path, write_yaml):
    """A batched sweep point reproduces the single run with the same parameters."""
    sweep = write_yaml("sweep.yaml", SWEEP)
    single = write_yaml("single.yaml", SPEC)
    assert invoke("run", sweep, "--out", tmp_path, "--workers", 1).exit_code == 0
    overrides = ["--set", "constraints[0].ppc.width=0.3", "--set", "controller.terms[0].kd=0.6",
                 "--set", "initial.x=0.5"]
    assert invoke("run", single, "--out", tmp_path, *overrides).exit_code == 0
    import numpy as np

    point = 1 * 2 * 2 + 1 * 2 + 1  # width index 1, kd index 1, zip row 1
    a = np.loadtxt(tmp_path / "sweep" / "runs" / str(point) / "timeseries.csv", delimiter=",", skiprows=1)
    b = np.loadtxt(tmp_path / "single" / "timeseries.csv", delimiter=",", skiprows=1)
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-13)


def test_sweep_with_a_bad_path_exits_2(tmp_path, write_yaml):
    config = write_yaml("sweep.yaml", SWEEP.replace("controller.terms[0].kd", "controller.terms[0].kdd"))
    result = invoke("run", config, "--out", tmp_path)
    assert result.exit_code == 2 and "kdd" in result.output


def test_failing_sweep_point_does_not_stop_the_others(tmp_path, write_yaml):
    config = write_yaml("sweep.yaml", SWEEP.replace("[0.1, 0.3, 0.6]", "[0.1, -0.3, 0.6]"))
    result = invoke("run", config, "--out", tmp_path, "--workers", 1)
    assert result.exit_code == 0, result.output
    rows = (tmp_path / "sweep" / "sweep.csv").read_text().splitlines()[1:]
    statuses = [row.split(",")[4] for row in rows]
    assert statuses.count("failed") == 4 and statuses.count("ok") == 8


def test_eq14_conflict_is_exit_2_with_the_reason(configs):
    result = invoke("validate", configs / "vector_potential/ex1_position_velocity.yaml",
                    "--set", "constraints[1].bound=0.2")
    assert result.exit_code == 2
    assert "eq 14" in result.output and "Traceback" not in result.output


def test_check_runs_a_paper_and_reports(tmp_path, write_yaml):
    configs = tmp_path / "configs"
    write_yaml("configs/demo/a.yaml", SPEC)
    write_yaml("configs/demo/_base.yaml", "this: is a base and is not run")
    result = invoke("check", "demo", "--configs", configs, "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    assert "1 passed, 0 failed" in result.output
    assert invoke("check", "nopaper", "--configs", configs).exit_code == 2
    reproduced = invoke("reproduce", "demo", "--configs", configs, "--out", tmp_path / "out")
    assert reproduced.exit_code == 0, reproduced.output
    report = (tmp_path / "out" / "REPORT.md").read_text()
    assert "demo caption" in report and "figures/figA.png" in report


def test_reproducing_papers_one_at_a_time_reports_all_of_them(tmp_path, write_yaml):
    configs = tmp_path / "configs"
    write_yaml("configs/demo/a.yaml", SPEC)
    write_yaml("configs/other/a.yaml", SPEC.replace("paper: demo", "paper: other").replace(
        "op: ge, value: 0.0", "op: ge, value: 5.0"))  # its claim fails: exit 1, still reported
    assert invoke("reproduce", "demo", "--configs", configs, "--out", tmp_path / "out").exit_code == 0
    assert invoke("reproduce", "other", "--configs", configs, "--out", tmp_path / "out").exit_code == 1
    report = (tmp_path / "out" / "REPORT.md").read_text()
    assert "## demo" in report and "## other" in report
    assert "All papers: checks 1/2 ok." in report  # no paper claim among them: no "0/0" line
    assert report.count("Reproduced 20") == 2  # each section says when it was made
    assert invoke("reproduce", "demo", "--configs", configs, "--out", tmp_path / "out").exit_code == 0
    assert (tmp_path / "out" / "REPORT.md").read_text().count("## demo") == 1  # replaced, not repeated


def test_cross_run_claims_do_not_depend_on_run_order(tmp_path, write_yaml):
    """`a_compare` sorts (and runs) before the run it compares with; check re-evaluates it afterwards."""
    configs = tmp_path / "configs"
    write_yaml("configs/demo/b_reference.yaml", SPEC.split("figures:")[0])
    compare = SPEC.split("figures:")[0].replace("kd: 0.6", "kd: 1.2") + """
expect:
  - {kind: check, metric: peak_control, op: ge, value_from: {run: demo/b_reference, metric: peak_control, factor: 0.5},
     claim: "peak control at least half the reference's"}
"""
    write_yaml("configs/demo/a_compare.yaml", compare)
    result = invoke("check", "demo", "--configs", configs, "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    claims = json.loads((tmp_path / "out" / "demo" / "a_compare" / "claims.json").read_text())
    assert claims[0]["passed"] and "demo/b_reference" in claims[0]["expected"]


def test_paired_sweeps_compare_point_by_point(tmp_path, write_yaml):
    """`distance_from` pairs two sweeps' rows over the same points: the stiffer PD ends elsewhere at every
    point; a sweep over other points cannot be paired and fails, saying why."""
    configs = tmp_path / "configs"
    sweep = "sweep:\n  grid:\n    initial.x: [1.0, 0.5, 2.0]\n"
    base = SPEC.split("figures:")[0].split("expect:")[0].replace("t_final: 8.0", "t_final: 2.0")
    write_yaml("configs/demo/b_soft.yaml", base + sweep)
    paired = """expect:
  - {kind: check, metric: end_distance, op: ge, value: 1.0e-3, over: rate, min_rate: 1.0, claim: "ends elsewhere",
     distance_from: {run: demo/b_soft, metrics: [final_state.x, final_state.v]}}
"""
    write_yaml("configs/demo/a_stiff.yaml", base.replace("kp: 1.0", "kp: 4.0") + sweep + paired)
    write_yaml("configs/demo/c_other.yaml", base + sweep.replace("2.0]", "3.0]") + paired)
    result = invoke("check", "demo", "--configs", configs, "--out", tmp_path / "out")
    assert result.exit_code == 1, result.output
    stiff, other = (json.loads((tmp_path / "out" / "demo" / n / "claims.json").read_text())[0]
                    for n in ("a_stiff", "c_other"))
    assert stiff["passed"] and stiff["measured"].startswith("3/3"), stiff
    assert not other["passed"] and "cannot pair point 2: initial.x" in other["expected"], other


def test_report_gives_each_figure_a_verdict_and_each_paper_a_summary(tmp_path, write_yaml):
    claims = """
expect:
  - {kind: paper, metric: state_min.x, op: ge, value: 0.0, figure: figA, claim: "x stays >= 0",
     quote: "the position never crosses the bound"}
  - {kind: finding, metric: final_time, op: gt, value: 1.0, figure: figA, claim: "runs long",
     quote: "settles at once", note: "it takes seconds"}
  - {kind: check, metric: peak_control, op: gt, value: 0.0, claim: "the controller acts"}
"""
    write_yaml("configs/demo/a.yaml", SPEC.split("expect:")[0] + claims)
    result = invoke("reproduce", "demo", "--configs", tmp_path / "configs", "--out", tmp_path / "out")
    assert result.exit_code == 0, result.output
    assert "paper statements reproduced 1/2 (1 not reproduced: findings); checks 1/1 ok" in result.output
    report = (tmp_path / "out" / "REPORT.md").read_text()
    assert "Summary: paper statements reproduced 1/2" in report
    assert "| partly (1/2 statements) |" in report
    assert "Not reproduced (findings)" in report and "\" Measured: it takes seconds (`final_time`" in report
    write_yaml("configs/demo/a.yaml", SPEC.split("expect:")[0] + claims.replace("note: \"it", "note: \"Measured: it"))
    assert invoke("reproduce", "demo", "--configs", tmp_path / "configs", "--out", tmp_path / "out").exit_code == 0
    report = (tmp_path / "out" / "REPORT.md").read_text()
    assert "\" Measured: it takes seconds (`final_time`" in report and "Measured: Measured" not in report
    kinds = [c["kind"] for c in json.loads((tmp_path / "out" / "demo" / "a" / "claims.json").read_text())]
    assert kinds == ["paper", "finding", "check"]
    broken = SPEC.split("expect:")[0].replace("gain: 2.0", "gain: 0.0") + claims  # PPC off: x goes negative
    write_yaml("configs/demo/a.yaml", broken)
    failed = invoke("check", "demo", "--configs", tmp_path / "configs", "--out", tmp_path / "out")
    assert failed.exit_code == 1 and "1 paper claims failed" in failed.output

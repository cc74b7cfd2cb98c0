"""A run never touches files outside --out, --force replaces only what pfnav created, and two runs never
write one run directory at once (issue 9, failures 1 and 6)."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from pfnav.cli import app
from tests.specs import POINT_MASS

SPEC = POINT_MASS + """initial: {x: 1.0, v: 0.0}
sim: {t_final: 1.0, dt: 0.01}
"""


def invoke(*args):
    return CliRunner().invoke(app, [str(a) for a in args])


def assert_bad_input(result, *fragments):
    assert result.exit_code == 2, result.output
    assert result.stderr.startswith("error: ") and result.stderr.count("\n") == 1, result.stderr
    assert "Traceback" not in result.output
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


@pytest.fixture
def victim(tmp_path) -> Path:
    """An unrelated folder with a file in it, outside --out."""
    folder = tmp_path / "victim"
    folder.mkdir()
    (folder / "thesis.tex").write_text("years of work")
    return folder


def assert_untouched(folder: Path):
    assert sorted(p.name for p in folder.iterdir()) == ["thesis.tex"]
    assert (folder / "thesis.tex").read_text() == "years of work"


def test_absolute_name_from_set_with_force_cannot_destroy_a_folder(tmp_path, write_yaml, victim):
    """Issue 9 failure 1: `--set name=$PWD/victim --force` deleted an unrelated folder, exit 0."""
    config = write_yaml("exp.yaml", SPEC)
    result = invoke("run", config, "--out", tmp_path / "out", "--set", f"name={victim}", "--force")
    assert_bad_input(result, str(config), "`name`", "relative path")
    assert_untouched(victim)


def test_absolute_name_in_the_file_is_refused(tmp_path, write_yaml, victim):
    config = write_yaml("exp.yaml", SPEC + f"name: {victim}\n")
    assert_bad_input(invoke("run", config, "--out", tmp_path / "out", "--force"), "`name`")
    assert_untouched(victim)


@pytest.mark.parametrize("name", ["../victim", "a/../../victim", "a//b", "a/./b", "a/", ".hidden", "-rf",
                                  "a\\b", "a b", "x/" * 9 + "x", ""])
def test_unsafe_names_are_refused(tmp_path, write_yaml, victim, name):
    config = write_yaml("exp.yaml", SPEC)
    out = tmp_path / "out"
    result = invoke("run", config, "--out", out, "--set", f"name='{name}'", "--force")
    assert_bad_input(result, "`name`")
    assert_untouched(victim)
    assert not out.exists() or not any(out.iterdir())


def test_nested_safe_names_are_fine(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    result = invoke("run", config, "--out", tmp_path / "out", "--set", "name=paper_1/fig-3.2_a")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "out" / "paper_1" / "fig-3.2_a" / "manifest.json").exists()


def test_a_symbolic_link_out_of_out_is_refused(tmp_path, write_yaml, victim):
    out = tmp_path / "out"
    out.mkdir()
    (out / "link").symlink_to(victim.parent)
    config = write_yaml("exp.yaml", SPEC)
    assert_bad_input(invoke("run", config, "--out", out, "--set", "name=link/victim", "--force"), "symbolic link")
    assert_untouched(victim)


def test_force_replaces_only_a_run_dir_pfnav_created(tmp_path, write_yaml, victim):
    """--force on a folder without pfnav's manifest.json: exit 2 explaining why; the folder stays."""
    config = write_yaml("exp.yaml", SPEC)
    result = invoke("run", config, "--out", tmp_path, "--set", "name=victim", "--force")
    assert_bad_input(result, str(victim), "manifest.json", "pfnav created")
    assert_untouched(victim)
    (victim / "manifest.json").write_text(json.dumps({"note": "not pfnav's"}))
    assert invoke("run", config, "--out", tmp_path, "--set", "name=victim", "--force").exit_code == 2
    assert (victim / "thesis.tex").exists()


def test_force_replaces_a_pfnav_run_dir(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    assert invoke("run", config, "--out", tmp_path).exit_code == 0
    (tmp_path / "exp" / "stale.txt").write_text("from the old run")
    result = invoke("run", config, "--out", tmp_path, "--force", "--set", "sim.t_final=0.5")
    assert result.exit_code == 0, result.output
    assert not (tmp_path / "exp" / "stale.txt").exists()


def test_force_does_not_delete_another_run_inside(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    assert invoke("run", config, "--out", tmp_path, "--set", "name=outer").exit_code == 0
    assert invoke("run", config, "--out", tmp_path, "--set", "name=outer/inner").exit_code == 0
    assert_bad_input(invoke("run", config, "--out", tmp_path, "--set", "name=outer", "--force"), "inner")
    assert (tmp_path / "outer" / "inner" / "manifest.json").exists()


def test_out_pointing_at_a_file_is_bad_input(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    not_a_dir = tmp_path / "results.txt"
    not_a_dir.write_text("keep me")
    assert_bad_input(invoke("run", config, "--out", not_a_dir), str(not_a_dir), "--out", "found a file")
    assert_bad_input(invoke("run", config, "--out", not_a_dir / "sub"), "--out")
    assert not_a_dir.read_text() == "keep me"


def _start_run(config: Path, out: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "pfnav.cli", "run", str(config), "--out", str(out), *extra],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_until_writing(out: Path, name: str, process: subprocess.Popen, timeout: float = 60.0) -> None:
    """Until the run's temp dir exists (it is writing its run directory)."""
    deadline = time.monotonic() + timeout
    while not list(out.glob(f".{name}.tmp-*")):
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "the first run never started writing"
        time.sleep(0.05)


# 1e7 steps: a run that lasts seconds even on the compiled engine, so the signal arrives mid-run
SLOW = SPEC.replace("sim: {t_final: 1.0, dt: 0.01}", "sim: {t_final: 1000.0, dt: 0.0001, record_dt: 1.0}")


def test_a_second_run_into_the_same_run_dir_is_refused_while_the_first_lives(tmp_path, write_yaml):
    """Issue 9 failure 6: two runs into one run dir at once both reported success. Once the first is
    killed (kill -9 leaves its lock file behind), its lock is taken over."""
    config = write_yaml("exp.yaml", SLOW)
    out = tmp_path / "out"
    first = _start_run(config, out)
    try:
        _wait_until_writing(out, "exp", first)
        second = invoke("run", config, "--out", out, "--force", "--set", "sim.t_final=1.0")
        assert_bad_input(second, f"pid {first.pid}", "writing this run directory")
        other_name = invoke("run", config, "--out", out, "--set", "name=other", "--set", "sim.t_final=1.0")
        assert other_name.exit_code == 0, other_name.output  # the lock is per run directory
    finally:
        first.send_signal(signal.SIGKILL)
        first.wait()
    lock = out / ".exp.lock"
    assert lock.read_text().strip() == str(first.pid)  # left behind by the dead run
    result = invoke("run", config, "--out", out, "--set", "sim.t_final=1.0")
    assert result.exit_code == 0, result.output
    assert not lock.exists()  # released and removed by the run that took it over


def test_sequential_runs_release_the_lock(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    assert invoke("run", config, "--out", tmp_path).exit_code == 0
    assert invoke("run", config, "--out", tmp_path, "--force").exit_code == 0
    assert not list(tmp_path.glob(".exp*"))


@pytest.mark.parametrize("reference", [
    "expect:\n  - {kind: check, metric: peak_control, op: ge, value_from: {run: /etc}, claim: c}\n",
    "figures:\n  - {type: sweep_overlay, id: f, parameter: x, references: {a: ../../etc}}\n",
])
def test_other_runs_are_read_from_inside_out_only(write_yaml, reference):
    """A claim's `value_from.run` and a figure's reference runs name runs under --out, nothing else."""
    result = invoke("validate", write_yaml("exp.yaml", SPEC + reference))
    assert_bad_input(result, "inside --out")
    assert "value_from.run" in result.stderr or "references" in result.stderr


def test_figures_are_copied_inside_out_only(tmp_path, write_yaml, victim):
    """A run's figures are copied to OUT/<paper>/figures, so `paper` is a name inside --out too."""
    figure = "figures:\n  - {type: response_phase, id: figA}\n"
    config = write_yaml("exp.yaml", SPEC + figure + f"paper: ../{victim.name}\n")
    assert_bad_input(invoke("run", config, "--out", tmp_path / "out"), "`paper`", "..")
    assert_untouched(victim)


@pytest.mark.parametrize("figure_id", ["../../escape", "/tmp/escape", "a/b"])
def test_a_figure_id_is_one_safe_file_name(tmp_path, write_yaml, figure_id):
    figure = f"figures:\n  - {{type: response_phase, id: '{figure_id}'}}\n"
    assert_bad_input(invoke("run", write_yaml("exp.yaml", SPEC + figure), "--out", tmp_path / "out"),
                     "`figures[0].id`")
    assert not list(tmp_path.rglob("*.png"))


def test_a_file_on_the_way_to_the_run_dir_is_bad_input(tmp_path, write_yaml):
    (tmp_path / "paper").write_text("a file, not a folder")
    result = invoke("run", write_yaml("exp.yaml", SPEC), "--out", tmp_path, "--set", "name=paper/exp")
    assert_bad_input(result, "`name`", "is a file")

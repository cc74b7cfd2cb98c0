"""Exit codes (issue 9, failure 7): 0 ok, 1 a claim failed, 2 bad input, 3 a run failed (its integration,
every point of a sweep, a write error, an internal error), with a one-line message and no traceback."""

import os
import resource
import signal
import subprocess
import sys
import time
from pathlib import Path

from typer.testing import CliRunner

from pfnav.cli import app
from tests.specs import POINT_MASS

ROOT = Path(__file__).resolve().parents[1]

SPEC = POINT_MASS + """initial: {x: 1.0, v: 0.0}
sim: {t_final: 1.0, dt: 0.01}
expect:
  - {kind: check, metric: final_time, op: ge, value: 0.0, claim: "it ran"}
"""
# RK4 with kp dt^2 = 1e4 is far outside its stability region: the state overflows within a few dozen steps.
DIVERGING = SPEC.replace("kp: 1.0,", "kp: 1.0e+6,").replace("sim: {t_final: 1.0, dt: 0.01}",
                                                          "sim: {t_final: 10.0, dt: 0.1}")


def invoke(*args):
    return CliRunner().invoke(app, [str(a) for a in args])


def assert_run_failed(result, *fragments):
    """Exit 3, one line on stderr, no traceback, no claim of success."""
    assert result.exit_code == 3, result.output
    assert result.stderr.startswith("error: ") and result.stderr.count("\n") == 1, result.stderr
    assert "Traceback" not in result.output and "wrote" not in result.stdout
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


def test_ok_is_0_and_a_failed_claim_is_1(tmp_path, write_yaml):
    config = write_yaml("exp.yaml", SPEC)
    assert invoke("run", config, "--out", tmp_path).exit_code == 0
    failing = write_yaml("claim.yaml", SPEC.replace("op: ge, value: 0.0", "op: ge, value: 5.0"))
    assert invoke("run", failing, "--out", tmp_path).exit_code == 1


def test_a_single_run_whose_integration_fails_exits_3(tmp_path, write_yaml):
    """On main it said `wrote ...` and exited 0."""
    config = write_yaml("diverge.yaml", DIVERGING)
    result = invoke("run", config, "--out", tmp_path)
    assert_run_failed(result, "diverge", "the integration failed", str(tmp_path / "diverge"))
    metrics = (tmp_path / "diverge" / "metrics.json").read_text()
    assert '"status": "failed"' in metrics  # the failed run is kept for diagnosis


def test_a_sweep_whose_every_point_fails_exits_3(tmp_path, write_yaml):
    sweep = DIVERGING + "sweep:\n  grid:\n    controller.terms[0].kp: [1.0e+6, 2.0e+6]\n"
    result = invoke("run", write_yaml("sweep.yaml", sweep), "--out", tmp_path, "--workers", 1)
    assert_run_failed(result, "every one of its 2 sweep points failed")


def test_a_sweep_whose_every_point_is_invalid_is_bad_input(tmp_path, write_yaml):
    """Exit 2 as for a single run with the same value (it was 3, a failed run), and nothing is written."""
    sweep = SPEC + "sweep:\n  grid:\n    plant.mass: [-1.0, -2.0]\n"
    result = invoke("run", write_yaml("bad.yaml", sweep), "--out", tmp_path / "out", "--workers", 1)
    assert result.exit_code == 2, result.output
    assert "every point of the sweep is invalid (point 0:" in result.stderr and "Traceback" not in result.output
    assert not (tmp_path / "out" / "bad").exists()


def test_an_invalid_point_names_its_value_as_written(tmp_path, write_yaml):
    sweep = SPEC.split("expect:")[0] + "sweep:\n  grid:\n    plant.mass: [-2.0, 1.0]\n"
    result = invoke("run", write_yaml("some.yaml", sweep), "--out", tmp_path, "--workers", 1)
    assert result.exit_code == 0, result.output
    assert "field `plant.mass`: Input should be greater than 0 (got -2.0)" in result.stderr, result.stderr
    assert "np.float64" not in (tmp_path / "some" / "sweep.csv").read_text()


def test_a_sweep_with_one_good_point_is_not_a_failed_run(tmp_path, write_yaml):
    sweep = DIVERGING.split("expect:")[0] + "sweep:\n  grid:\n    controller.terms[0].kp: [1.0e+6, 1.0]\n"
    result = invoke("run", write_yaml("sweep.yaml", sweep), "--out", tmp_path, "--workers", 1)
    assert result.exit_code == 0, result.output
    assert result.stderr.startswith("warning: 1 of 2 sweep points failed (point 0: "), result.stderr


def test_check_exits_3_when_a_run_fails(tmp_path, write_yaml):
    write_yaml("configs/demo/a_good.yaml", SPEC)
    write_yaml("configs/demo/b_diverge.yaml", DIVERGING)
    result = invoke("check", "demo", "--configs", tmp_path / "configs", "--out", tmp_path / "out")
    assert result.exit_code == 3, result.output
    assert "run demo/b_diverge failed" in result.stderr and "Traceback" not in result.output


def test_an_internal_error_exits_3_with_the_traceback_in_a_log(tmp_path, write_yaml, monkeypatch):
    """On main an internal crash exited 1, the code of a failed claim, with a traceback."""
    import pfnav.runner

    def crash(*args, **kwargs):
        raise ZeroDivisionError("a bug deep inside")

    monkeypatch.setattr(pfnav.runner, "_run_single", crash)
    out = tmp_path / "out"
    result = invoke("run", write_yaml("exp.yaml", SPEC), "--out", out)
    assert_run_failed(result, "internal error", "ZeroDivisionError: a bug deep inside", str(out / "logs"))
    logs = list((out / "logs").glob("pfnav-*.log"))
    assert len(logs) == 1 and logs[0].name in result.stderr
    text = logs[0].read_text()
    assert "Traceback" in text and "a bug deep inside" in text and "crash" in text
    assert not (out / "exp").exists() and not list(out.glob(".exp*"))  # no half-written run dir, lock released


def _file_size_limit(limit: int):
    def apply():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails with EFBIG, like a full disk
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    return apply


def test_a_write_error_exits_3_and_keeps_the_previous_run(tmp_path, write_yaml):
    """A write that fails midway (a full disk; here: a file-size limit) gives one line and exit 3, and the
    run directory written before is left as it was."""
    config = write_yaml("exp.yaml", SPEC)
    out = tmp_path / "out"
    assert invoke("run", config, "--out", out).exit_code == 0
    before = {p.name: p.read_bytes() for p in (out / "exp").iterdir() if p.is_file()}
    longer = ["--set", "sim.t_final=30.0"]  # a timeseries of 3,001 rows, ~0.4 MB
    result = subprocess.run([sys.executable, "-m", "pfnav.cli", "run", str(config), "--out", str(out), "--force",
                             *longer], capture_output=True, text=True, timeout=300, cwd=ROOT,
                            preexec_fn=_file_size_limit(128 * 1024), check=False)
    assert result.returncode == 3, result.stderr
    assert result.stderr.startswith("error: could not write the results") and result.stderr.count("\n") == 1
    assert "File too large" in result.stderr and "Traceback" not in result.stderr + result.stdout
    assert "wrote" not in result.stdout
    after = {p.name: p.read_bytes() for p in (out / "exp").iterdir() if p.is_file()}
    assert after == before
    assert not list(out.glob(".exp*"))  # no temp dir or lock left behind


def test_negative_workers_are_bad_input(tmp_path, write_yaml):
    """On main `--workers -3` ran silently serial."""
    config = write_yaml("exp.yaml", SPEC)
    for command in (["run", config, "--out", tmp_path], ["check", "demo", "--configs", tmp_path]):
        result = invoke(*command, "--workers", -3)
        assert result.exit_code == 2, result.output
        assert "--workers" in result.stderr and "-3" in result.stderr and "Traceback" not in result.output
    assert not (tmp_path / "exp").exists()


def test_exit_codes_are_documented():
    help_text = " ".join(invoke("--help").output.split())
    for text in ("Exit codes", "0 ok", "1 a claim failed", "2 bad input", "3 a run failed"):
        assert text in help_text
    assert "Exit 0 ok, 1 a claim failed, 2 bad input, 3" in " ".join(invoke("run", "--help").output.split())
    readme = (ROOT / "README.md").read_text()
    section = readme.split("### Exit codes", 1)[1].split("\n#", 1)[0]
    for code in ("`0`", "`1`", "`2`", "`3`"):
        assert code in section


def test_ctrl_c_in_a_single_run_exits_130_and_leaves_nothing_half_written(tmp_path, write_yaml):
    # 1e7 steps: a run that lasts seconds even on the compiled engine, so the signal arrives mid-run
    slow = SPEC.replace("sim: {t_final: 1.0, dt: 0.01}", "sim: {t_final: 1000.0, dt: 0.0001, record_dt: 1.0}")
    config = write_yaml("exp.yaml", slow)
    out = tmp_path / "out"
    process = subprocess.Popen([sys.executable, "-m", "pfnav.cli", "run", str(config), "--out", str(out)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not list(out.glob(".exp.tmp-*")):
        assert process.poll() is None and time.monotonic() < deadline, process.communicate()
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    stdout, stderr = process.communicate(timeout=60)
    assert process.returncode == 130, stderr
    assert stderr.startswith("error: interrupted") and stderr.count("\n") == 1 and "Traceback" not in stderr
    assert not (out / "exp").exists() and not list(out.glob(".exp*"))


def test_a_ctrl_c_landing_inside_an_exec_still_exits_130(tmp_path, write_yaml):
    # CI's cold start once took the signal while a dataclass was being created (an exec of a string): under
    # `python -m`, CPython 3.11 then killed itself with SIGINT at exit (status -2) although pfnav handled it
    config = write_yaml("exp.yaml", SPEC)
    (tmp_path / "interrupted_run.py").write_text(
        "import sys\nimport pfnav.runner\nfrom pfnav import cli\n"
        "def interrupted(*args, **kwargs):\n    exec('raise KeyboardInterrupt')\n"
        "pfnav.runner.run_config = interrupted\n"
        f"sys.argv = ['pfnav', 'run', {str(config)!r}, '--out', {str(tmp_path / 'out')!r}]\ncli.main()\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(tmp_path), str(ROOT)])}
    done = subprocess.run([sys.executable, "-m", "interrupted_run"], capture_output=True, text=True,
                          timeout=120, env=env)
    assert done.returncode == 130, done.stderr
    assert done.stderr.startswith("error: interrupted") and "Traceback" not in done.stderr

"""`pfnav check --jobs`: configs run at once in spawned processes give what one after the other gives."""

import json

from tests.test_cli import SPEC, SWEEP, invoke


def _configs(tmp_path, write_yaml):
    write_yaml("configs/demo/a_single.yaml", SPEC.split("figures:")[0])
    write_yaml("configs/demo/b_sweep.yaml", SWEEP)
    write_yaml("configs/demo/c_single.yaml", SPEC.split("figures:")[0]
               .replace("kd: 0.6", "kd: 1.2"))
    return tmp_path / "configs"


def _claims(out):
    summary = json.loads((out / "summary.json").read_text())
    return [(run["name"], [(c["claim"], c["measured"], c["passed"]) for c in run["claims"]])
            for run in summary["runs"]]


def test_two_jobs_give_the_claims_and_bytes_of_one(tmp_path, write_yaml):
    configs = _configs(tmp_path, write_yaml)
    one = invoke("check", "demo", "--configs", configs, "--out", tmp_path / "one", "--jobs", 1)
    two = invoke("check", "demo", "--configs", configs, "--out", tmp_path / "two", "--jobs", 2)
    assert one.exit_code == two.exit_code == 0, (one.output, two.output)
    assert _claims(tmp_path / "one") == _claims(tmp_path / "two")
    assert [run for run, _ in _claims(tmp_path / "two")] == ["demo/a_single", "demo/b_sweep", "demo/c_single"]
    for name in ("demo/b_sweep/sweep.csv", "demo/a_single/timeseries.csv", "demo/c_single/metrics.json"):
        assert (tmp_path / "one" / name).read_bytes() == (tmp_path / "two" / name).read_bytes(), name


def test_bad_input_in_a_job_is_exit_2_naming_the_file(tmp_path, write_yaml):
    configs = _configs(tmp_path, write_yaml)
    write_yaml("configs/demo/d_bad.yaml", SPEC.replace("kd: 0.6", "kd: oops"))
    result = invoke("check", "demo", "--configs", configs, "--out", tmp_path / "out", "--jobs", 2)
    assert result.exit_code == 2 and "d_bad.yaml" in result.output and "kd" in result.output, result.output
    assert "Traceback" not in result.output


def test_jobs_out_of_range_is_bad_input(tmp_path, write_yaml):
    configs = _configs(tmp_path, write_yaml)
    result = invoke("check", "demo", "--configs", configs, "--jobs", -1)
    assert result.exit_code == 2 and "--jobs" in result.output


def test_ctrl_c_stops_every_job_and_exits_130(tmp_path, write_yaml):
    """The terminal's Ctrl-C reaches the whole process group; the jobs end too (a job left waiting would
    hold the pipes open: communicate would time out)."""
    import os
    import signal
    import subprocess
    import sys
    import time

    slow = SPEC.split("figures:")[0].replace("sim: {t_final: 8.0, dt: 0.01, batch_size: 3}",
                                             "sim: {t_final: 1000.0, dt: 0.0001, record_dt: 1.0}")
    for name in ("a", "b", "c"):
        write_yaml(f"configs/demo/{name}.yaml", slow)
    out = tmp_path / "out"
    process = subprocess.Popen([sys.executable, "-m", "pfnav.cli", "check", "demo", "--configs", tmp_path / "configs",
                                "--out", out, "--jobs", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               text=True, start_new_session=True)
    deadline = time.monotonic() + 90
    while len(list((out / "demo").glob(".*.tmp-*"))) < 2:  # both jobs are integrating
        assert process.poll() is None and time.monotonic() < deadline, process.communicate()
        time.sleep(0.05)
    os.killpg(process.pid, signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130, stderr
    assert "error: interrupted" in stderr and "Traceback" not in stderr
    assert not list((out / "demo").glob(".*"))  # no half-written run directory left

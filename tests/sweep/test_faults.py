"""Faults: a worker killed mid-chunk, Ctrl-C / SIGTERM / kill -9 of the run, resume, an external dask
cluster. The CLI runs as a real process here (signals, orphans, exit codes)."""

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pfnav.sweep.pool import run_pool
from tests.specs import POINT_MASS, POSITION_PPC

SWEEP = """
name: faults
""" + POINT_MASS + "constraints:\n" + POSITION_PPC + """initial: {x: 1.0, v: 0.0}
sim: {t_final: 3.0, dt: 0.001, record_dt: 0.02, batch_size: 2}
sweep:
  random:
    n: 16
    seed: 4
    parameters:
      constraints[0].ppc.width: {low: 0.1, high: 0.8}
  save_timeseries: {first: 3}
"""
PFNAV = [sys.executable, "-m", "pfnav.cli"]


def _die_or_square(payload):
    marker, value, mode = payload
    if mode == "always" or (mode == "once" and not os.path.exists(marker)):
        Path(marker).touch()
        os.kill(os.getpid(), signal.SIGKILL)
    return value * value


def test_a_dead_worker_costs_one_retry_then_its_chunk_only(tmp_path):
    payloads = [(str(tmp_path / f"m{i}"), i, mode) for i, mode in enumerate(["ok", "once", "ok", "always", "ok"])]
    results = list(run_pool(payloads, 2, _die_or_square, lambda p, why: ("failed", p[1], why)))
    ok = sorted(r for r in results if not isinstance(r, tuple))
    failed = [r for r in results if isinstance(r, tuple)]
    assert ok == [0, 1, 4, 16]  # chunk 1 died once and was retried
    assert len(failed) == 1 and failed[0][1] == 3 and "died twice" in failed[0][2] and "signal 9" in failed[0][2]


@pytest.fixture(scope="module")
def config(tmp_path_factory):
    folder = tmp_path_factory.mktemp("faults")
    path = folder / "faults.yaml"
    path.write_text(SWEEP)
    reference = folder / "reference"
    subprocess.run([*PFNAV, "run", str(path), "--out", str(reference), "--workers", "1"], check=True,
                   capture_output=True, timeout=300)
    return path, reference / "faults"


def _start(config_path, out, workers=2):
    return subprocess.Popen([*PFNAV, "run", str(config_path), "--out", str(out), "--workers", str(workers)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _children(pid):
    try:
        text = Path(f"/proc/{pid}/task/{pid}/children").read_text()
    except OSError:
        return []
    return [int(c) for c in text.split()]


def _wait_for_journal(out, process, lines=1, timeout=120):
    journal = out / ".faults.journal" / "chunks.jsonl"
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if journal.exists() and len(journal.read_text().splitlines()) >= lines and len(_children(process.pid)) == 2:
            return journal
        assert process.poll() is None, process.communicate()
        time.sleep(0.05)
    raise AssertionError("no chunk finished in time")


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    stat = Path(f"/proc/{pid}/stat").read_text() if Path(f"/proc/{pid}/stat").exists() else ""
    return bool(stat) and stat.split(")")[-1].split()[0] != "Z"


def _same_outputs(a: Path, b: Path):
    names = ["sweep.csv", *(f"runs/{i}/timeseries.csv" for i in range(3))]
    for name in names:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
    assert not (a / "runs" / "3").exists()


def test_killing_a_worker_loses_no_point(config, tmp_path):
    path, reference = config
    process = _start(path, tmp_path)
    _wait_for_journal(tmp_path, process)
    victim = _children(process.pid)[0]
    os.kill(victim, signal.SIGKILL)
    _, err = process.communicate(timeout=300)
    assert process.returncode == 0, err
    _same_outputs(tmp_path / "faults", reference)


@pytest.mark.parametrize(("signum", "code"), [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_interrupt_stops_workers_keeps_the_journal_and_resumes(config, tmp_path, signum, code):
    path, reference = config
    process = _start(path, tmp_path)
    journal = _wait_for_journal(tmp_path, process)
    workers = _children(process.pid)
    sent = time.monotonic()
    process.send_signal(signum)
    _, err = process.communicate(timeout=30)
    stopped = time.monotonic() - sent
    assert process.returncode == code, err
    assert "--resume" in err and "Traceback" not in err
    assert stopped < 5  # ~2 s on a quiet machine; generous for a loaded CI
    assert not any(_alive(w) for w in workers)  # no orphan
    kept = len(journal.read_text().splitlines())
    assert kept >= 1
    again = subprocess.run([*PFNAV, "run", str(path), "--out", str(tmp_path), "--workers", "2"], capture_output=True,
                           text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert f"resuming: {kept} finished chunks" in again.stderr
    _same_outputs(tmp_path / "faults", reference)
    assert not journal.parent.exists()
    finished = subprocess.run([*PFNAV, "run", str(path), "--out", str(tmp_path), "--resume"], capture_output=True,
                              text=True, timeout=120)
    assert finished.returncode == 0 and "nothing to do" in finished.stderr


def test_kill_9_of_the_run_leaves_no_orphan_and_the_rerun_resumes(config, tmp_path):
    path, reference = config
    process = _start(path, tmp_path)
    _wait_for_journal(tmp_path, process)
    workers = _children(process.pid)
    process.kill()
    process.communicate(timeout=30)
    deadline = time.monotonic() + 5
    while any(_alive(w) for w in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(_alive(w) for w in workers)  # they died with their parent
    again = subprocess.run([*PFNAV, "run", str(path), "--out", str(tmp_path)], capture_output=True, text=True,
                           timeout=300)
    assert again.returncode == 0, again.stderr
    assert "resuming" in again.stderr
    assert "the temp dir of a run that died" in again.stderr and not list(tmp_path.glob(".faults.tmp-*"))
    _same_outputs(tmp_path / "faults", reference)


def test_an_external_dask_cluster_gives_the_process_pool_bytes(config, tmp_path):
    pytest.importorskip("distributed")
    dask = shutil.which("dask", path=str(Path(sys.executable).parent)) or shutil.which("dask")
    if dask is None:
        pytest.skip("no dask CLI")
    path, reference = config
    scheduler_file = tmp_path / "scheduler.json"
    common = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    scheduler = subprocess.Popen([dask, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                                  "--scheduler-file", str(scheduler_file)], **common)
    worker = None
    try:
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        import json

        address = json.loads(scheduler_file.read_text())["address"]
        worker = subprocess.Popen([dask, "worker", "--scheduler-file", str(scheduler_file), "--nworkers", "2",
                                   "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1"], **common)
        env = {**os.environ, "PFNAV_DASK_SCHEDULER": address}
        result = subprocess.run([*PFNAV, "run", str(path), "--out", str(tmp_path / "out"), "--backend", "dask"],
                                capture_output=True, text=True, timeout=300, env=env)
        assert result.returncode == 0, result.stderr
        _same_outputs(tmp_path / "out" / "faults", reference)
    finally:
        for process in (worker, scheduler):
            if process is not None:
                process.terminate()
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    process.kill()


def _dask_die_or_ok(payload):
    from pfnav.sweep.engine import ChunkResult

    marker, mode = payload.key, payload.spec_data["mode"]
    if mode == "always" or (mode == "once" and not os.path.exists(marker)):
        Path(marker).touch()
        os.kill(os.getpid(), signal.SIGKILL)
    return ChunkResult.build(payload.chunk, payload.indices.tolist(), ["m"], [[1.0]], ["ok"], [""])


def test_a_dead_dask_worker_costs_one_retry_then_its_chunk_only(tmp_path, monkeypatch):
    pytest.importorskip("distributed")
    import numpy as np

    from pfnav.sweep.dask_backend import execute_dask
    from pfnav.sweep.engine import ChunkPayload

    monkeypatch.delenv("PFNAV_DASK_SCHEDULER", raising=False)
    modes = ["ok", "once", "always", "ok"]
    payloads = [ChunkPayload(c, str(tmp_path / f"m{c}"), {"mode": mode}, [], np.empty((1, 0)), np.array([c]),
                             np.array([], dtype=int)) for c, mode in enumerate(modes)]
    results = {r.chunk: r for r in execute_dask(payloads, 2, _dask_die_or_ok)}
    assert sorted(results) == [0, 1, 2, 3]
    assert [results[c].status for c in range(4)] == [["ok"], ["ok"], ["failed"], ["ok"]]
    assert "dask" in results[2].errors[0]

"""Progress: a line per ~10 % of a sweep outside a terminal (CI logs), and a resume hint that repeats every
option given."""

import io
import shlex

from pfnav.progress import SweepProgress
from pfnav.runner import resume_command


def test_a_log_gets_one_line_per_tenth_of_the_points():
    log = io.StringIO()
    with SweepProgress(True, 100, 25, "lab/sweep", stream=log, terminal=False, quiet_seconds=0.0) as advance:
        advance(3)  # points refused before running: no chunk
        for _ in range(25):
            advance(4 if _ < 24 else 1, 1)
    lines = log.getvalue().splitlines()
    assert len(lines) == 10, lines
    assert lines[0].startswith("lab/sweep: 11/100 points (11%), 2/25 chunks,") and "ETA" in lines[0]
    assert lines[-1].startswith("lab/sweep: 100/100 points (100%), 25/25 chunks,") and "ETA" not in lines[-1]


def test_a_short_sweep_prints_nothing_and_a_long_one_starts_after_the_quiet_time(monkeypatch):
    import pfnav.progress

    clock = iter([0.0, 1.0, 2.0, 30.0, 31.0])
    monkeypatch.setattr(pfnav.progress.time, "perf_counter", lambda: next(clock))
    log = io.StringIO()
    with SweepProgress(True, 4, 4, "s", stream=log, terminal=False, quiet_seconds=20.0) as advance:
        advance(1, 1)  # t = 1: 25 %, quiet
        advance(1, 1)  # t = 2: 50 %, quiet
        advance(1, 1)  # t = 30: 75 %, printed
    assert log.getvalue().splitlines() == ["s: 3/4 points (75%), 3/4 chunks, 0:31 elapsed, ETA 0:10"]


def test_a_disabled_progress_is_silent():
    log = io.StringIO()
    with SweepProgress(False, 10, 2, "x", stream=log, terminal=False) as advance:
        advance(10, 2)
    assert log.getvalue() == ""


def test_the_resume_hint_repeats_every_option(monkeypatch):
    import pfnav.plugins

    monkeypatch.setattr(pfnav.plugins, "command_line_plugins", lambda: ["mylab.terms"])
    hint = shlex.split(resume_command("my sweep.yaml", ["sim.dt=0.02", "name=a b"], "out", True, 2, "dask"))
    assert hint == ["pfnav", "--plugins", "mylab.terms", "run", "my sweep.yaml", "--set", "sim.dt=0.02", "--set",
                    "name=a b", "--out", "out", "--workers", "2", "--backend", "dask", "--force", "--resume"]
    assert "--workers" not in resume_command("s.yaml", [], "out", False, None, "process")  # not given: not repeated

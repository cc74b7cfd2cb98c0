"""The engine end to end: determinism over workers and backends, streaming, files written, NaN inputs."""

import random

import numpy as np
import pytest
from typer.testing import CliRunner

from pfnav.cli import app
from pfnav.sweep.engine import ChunkResult
from pfnav.sweep.store import SweepCsv
from tests.specs import POINT_MASS, POSITION_PPC

runner = CliRunner()

SWEEP = POINT_MASS + "constraints:\n" + POSITION_PPC + """initial: {x: 1.0, v: 0.0}
sim: {t_final: 4.0, dt: 0.01, batch_size: 7}
sweep:
  random:
    n: 40
    seed: 1
    parameters:
      constraints[0].ppc.width: {low: 0.1, high: 0.8}
      controller.terms[0].kd: {low: 0.2, high: 1.0}
  save_timeseries: {first: 5}
"""


def run(*args):
    return runner.invoke(app, ["run", *map(str, args)])


def test_identical_bytes_for_1_and_2_workers_and_dask(tmp_path, write_yaml):
    config = write_yaml("s.yaml", SWEEP)
    outs = {}
    for label, extra in [("w1", ["--workers", 1]), ("w2", ["--workers", 2]),
                         ("dask", ["--workers", 2, "--backend", "dask"])]:
        if label == "dask":
            pytest.importorskip("distributed")
        result = run(config, "--out", tmp_path / label, *extra)
        assert result.exit_code == 0, result.output
        outs[label] = tmp_path / label / "s"
    files = sorted(p.relative_to(outs["w1"]).as_posix() for p in outs["w1"].rglob("*.csv"))
    assert files == ["runs/0/timeseries.csv", "runs/1/timeseries.csv", "runs/2/timeseries.csv",
                     "runs/3/timeseries.csv", "runs/4/timeseries.csv", "sweep.csv"]  # first: 5
    for label in ("w2", "dask"):
        for name in files:
            assert (outs[label] / name).read_bytes() == (outs["w1"] / name).read_bytes(), (label, name)


def test_fixed_step_results_do_not_depend_on_the_chunking(tmp_path, write_yaml):
    """Chunks never depend on the workers (a solve_ivp batch shares its step sizes, so there they must not);
    with fixed-step RK4 every point's arithmetic is elementwise, so even another chunking gives the same
    bytes: batch_size 1, 7 (uneven: 6 chunks of 6-7 points), 40 and automatic."""
    outs = []
    for size in ["1", "7", "40", "null"]:
        config = write_yaml(f"c{size}.yaml", SWEEP.replace("batch_size: 7", f"batch_size: {size}"))
        result = run(config, "--out", tmp_path / size, "--workers", 2)
        assert result.exit_code == 0, result.output
        outs.append(tmp_path / size / f"c{size}")
    reference = (outs[0] / "sweep.csv").read_bytes()
    assert len(reference.splitlines()) == 41
    for out in outs[1:]:
        assert (out / "sweep.csv").read_bytes() == reference, out
        assert (out / "runs/4/timeseries.csv").read_bytes() == (outs[0] / "runs/4/timeseries.csv").read_bytes()


def test_a_sweep_without_time_series_writes_a_fixed_set_of_files(tmp_path, write_yaml):
    config = write_yaml("s.yaml", SWEEP.replace("{first: 5}", "none").replace("n: 40", "n: 300"))
    assert run(config, "--out", tmp_path, "--workers", 1).exit_code == 0
    written = sorted(p.relative_to(tmp_path / "s").as_posix() for p in (tmp_path / "s").rglob("*"))
    assert written == ["claims.json", "config.yaml", "manifest.json", "metrics.json", "sweep.csv"]
    assert len((tmp_path / "s" / "sweep.csv").read_text().splitlines()) == 301
    assert not list(tmp_path.glob(".*"))  # no journal or temp dir left behind


def test_sweep_csv_rows_stream_in_point_order_whatever_the_chunk_order(tmp_path):
    n = 12
    columns = {"p": np.arange(n) * 0.5}
    chunks = [[0, 1, 2], [3, 4, 5], [6, 7], [9, 10, 11]]  # point 8 failed its checks
    # the rows formatted in the parent (a journaled chunk), or whole in the worker (given its parameters)
    results = [ChunkResult.build(c, idx, ["m"], [[i * 1.25 for i in idx]], ["ok"] * len(idx), [""] * len(idx),
                                 wanted=("m",), params=[columns["p"][idx].tolist()] if c % 2 else None)
               for c, idx in enumerate(chunks)]
    assert results[1].rows == ["3,1.5,ok,,3.75", "4,2.0,ok,,5.0", "5,2.5,ok,,6.25"] and results[0].rows is None
    texts = []
    for seed in range(4):
        order = results[:]
        random.Random(seed).shuffle(order)
        path = tmp_path / f"sweep{seed}.csv"
        writer = SweepCsv(path, columns, n, {8: "bad value"}, [0], [0] * len(chunks), ["m"])
        for k, result in enumerate(order):
            writer.add(result, 0)
            lines = path.read_text().splitlines()
            done = {i for r in order[: k + 1] for i in r.indices} | {8}
            prefix = next(i for i in range(n + 1) if i not in done)  # rows before the first missing point
            assert len(lines) == 1 + prefix  # header + every row already decided, nothing else
        writer.close()
        texts.append(path.read_bytes())
    assert len(set(texts)) == 1
    assert texts[0].decode().splitlines()[9] == "8,4.0,failed,bad value,"


def test_a_nan_in_a_grid_is_bad_input_naming_the_point(tmp_path, write_yaml):
    """A literal NaN in a grid is rejected before any work (exit 2), not a lost sweep (issue 9, item 3)."""
    config = write_yaml("s.yaml", SWEEP.split("sweep:")[0] + "sweep:\n  grid:\n    initial.x: [1.0, .nan, 0.5]\n")
    result = run(config, "--out", tmp_path, "--workers", 1)
    assert result.exit_code == 2, result.output
    assert "sweep.grid.initial.x[1]" in result.output and not (tmp_path / "s").exists()


def test_a_single_run_with_the_dask_backend_closes_the_cluster_it_started(tmp_path, write_yaml):
    pytest.importorskip("distributed")
    import threading

    config = write_yaml("single.yaml", POINT_MASS + "initial: {x: 1.0, v: 0.0}\nsim: {t_final: 1.0, dt: 0.01}\n")
    result = run(config, "--out", tmp_path, "--backend", "dask", "--workers", 1)
    assert result.exit_code == 0, result.output
    assert (tmp_path / "single" / "timeseries.csv").exists()
    assert not [t for t in threading.enumerate() if t.name == "pfnav-dask-start"]


def test_groups_with_other_metric_columns_share_one_header_blank_where_missing(tmp_path):
    n = 6
    columns = {"p": np.array([0.5, 1.0, 1.5, 2.0, 2.5, 3.0])}
    # group 0 (points 0, 2, 4) has metrics a, b; group 1 (points 1, 3) has b, c; point 5 failed its checks
    specs = [(0, [0, 2], ["a", "b"], [[1.0, 3.0], [10.0, 30.0]]), (1, [1, 3], ["b", "c"], [[20.0, 40.0], [2, 4]]),
             (0, [4], ["a", "b"], [[5.0], [50.0]])]
    results = [ChunkResult.build(c, idx, names, cols, ["ok"] * len(idx), [""] * len(idx),
                                 params=[columns["p"][idx].tolist()] if c != 1 else None)
               for c, (_, idx, names, cols) in enumerate(specs)]
    for order in ([0, 1, 2], [2, 1, 0]):
        path = tmp_path / f"sweep{order[0]}.csv"
        writer = SweepCsv(path, columns, n, {5: "bad"}, [0, 1], [g for g, *_ in specs], [])
        for c in order:
            writer.add(results[c], specs[c][0])
        writer.close()
        assert path.read_text().splitlines() == [
            "index,p,status,error,a,b,c", "0,0.5,ok,,1.0,10.0,", "1,1.0,ok,,,20.0,2", "2,1.5,ok,,3.0,30.0,",
            "3,2.0,ok,,,40.0,4", "4,2.5,ok,,5.0,50.0,", "5,3.0,failed,bad,,,"]
        assert writer.status == ["ok"] * 5 + ["failed"]

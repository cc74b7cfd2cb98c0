"""The dask backend computes the same chunks as the process pool: bit-identical sweep outputs."""

import pytest
from typer.testing import CliRunner

from pfnav.cli import app
from tests.test_cli import SWEEP

pytest.importorskip("distributed")


def test_dask_backend_matches_process_backend(tmp_path, write_yaml):
    config = write_yaml("sweep.yaml", SWEEP)
    runner = CliRunner()
    local = runner.invoke(app, ["run", str(config), "--out", str(tmp_path / "local"), "--workers", "1"])
    assert local.exit_code == 0, local.output
    dask = runner.invoke(app, ["run", str(config), "--out", str(tmp_path / "dask"), "--workers", "2",
                               "--backend", "dask"])
    assert dask.exit_code == 0, dask.output
    for name in ["sweep.csv", *(f"runs/{i}/timeseries.csv" for i in range(12))]:
        assert (tmp_path / "dask/sweep" / name).read_bytes() == (tmp_path / "local/sweep" / name).read_bytes()

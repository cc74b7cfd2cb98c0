"""Golden data of the Example 1 figures (pytest-regressions style: pin the data, not the pixels).

The golden files hold every 50th sample (0.5 s) of the figure's timeseries, written at 12 significant
digits by the run that produced the checked-in figures. Tolerance 1e-9: far above the golden files'
rounding (1e-12 relative) and far below any visible change of the curves.
Regenerate after an intended change of the numerics by re-running the config and subsampling.
"""

from pathlib import Path

import numpy as np
import pytest

from pfnav.runner import run_config

DATA = Path(__file__).resolve().parents[1] / "data"


@pytest.mark.parametrize("name", ["ex1_free", "ex1_position_velocity"])
def test_figure_data_matches_golden(tmp_path, configs, name):
    run_config(configs / f"vector_potential/{name}.yaml", out=tmp_path, progress=False, draw=False)
    produced = tmp_path / "vector_potential" / name / "timeseries.csv"
    golden = DATA / f"{name}_golden.csv"
    assert produced.read_text().splitlines()[0] == golden.read_text().splitlines()[0]
    data = np.loadtxt(produced, delimiter=",", skiprows=1)[::50]
    expected = np.loadtxt(golden, delimiter=",", skiprows=1)
    np.testing.assert_allclose(data, expected, rtol=0, atol=1e-9)

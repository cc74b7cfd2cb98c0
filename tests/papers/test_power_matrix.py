"""Every paper's declared ablations (issue 18): `pfnav power PAPER --quick` finds each one killed by a
`paper` claim or a physics `check` (the acceptance of issue 18; the full matrix runs in `make reproduce`).
An ablation no claim catches is named in the failure with the runs it was tried on."""

import pytest

from pfnav.power import run_power
from tests.conftest import CONFIGS

PAPERS = sorted(p.name for p in CONFIGS.iterdir() if p.is_dir())


@pytest.mark.parametrize("paper", PAPERS)
def test_every_declared_ablation_is_caught_by_a_claim(tmp_path, paper):
    files = sorted(f for f in (CONFIGS / paper).glob("*.yaml") if not f.name.startswith("_"))
    [power] = run_power(files, tmp_path, quick=True, workers=1) or [None]
    if power is None:
        pytest.fail(f"{paper}: no configs")
    uncaught = {e["ablation"]: e["runs"] for e in power.entries if e["ablation"] in power.uncaught}
    assert not uncaught, f"{paper}: ablations caught by no claim (the runs tried): {uncaught}"
    unbuildable = {e["ablation"]: e["errors"] for e in power.entries if e["errors"]}
    assert not unbuildable, f"{paper}: ablations that a config cannot build: {unbuildable}"

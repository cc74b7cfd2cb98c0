"""Every paper's declared ablations (issue 18): `pfnav power PAPER --quick` finds each one killed by a
`paper` claim or a physics `check` (the acceptance of issue 18; the full matrix runs in `make reproduce`).
An ablation no claim catches is named in the failure with the runs it was tried on.

Not in `make test` (the quick matrices take ~5 min of CPU per paper here): `make power-matrix`, which
`.ci/run` runs after `pfnav check all`. The quick plan tries every ablation on one config per figure its
components' users state until a `paper` claim kills it, so its blind spots are the full matrix's."""

import pytest

from pfnav.power import run_power
from tests.conftest import CONFIGS

PAPERS = sorted(p.name for p in CONFIGS.iterdir() if p.is_dir())

# Declared ablations that no claim catches yet, with the reason (each paper's README lists them); the test
# fails when one of them becomes caught, so that this list stays true, and for any other uncaught ablation.
KNOWN_BLIND = {
    "vector_potential": {
        # blind for good: the paper leaves u_d's V(q) and support open and its one damping statement (Fig 9) is
        # one-sided; both only add damping (configs/vector_potential/README.md, with the numbers)
        "normal_damping.band_doubled": "u_d acting out to 2 delta: more damping, which no paper statement bounds",
        "normal_damping.flat_strength": "u_d's V(q) = b (an open choice of the paper's eq): more damping",
    },
}


@pytest.mark.power_matrix  # tens of minutes per paper: `make power-matrix`, not `make test`
@pytest.mark.parametrize("paper", PAPERS)
def test_every_declared_ablation_is_caught_by_a_claim(tmp_path, paper):
    files = sorted(f for f in (CONFIGS / paper).glob("*.yaml") if not f.name.startswith("_"))
    [power] = run_power(files, tmp_path, quick=True, workers=1) or [None]
    if power is None:
        pytest.fail(f"{paper}: no configs")
    uncaught = {e["ablation"]: e["runs"] for e in power.entries if e["ablation"] in power.uncaught}
    known = KNOWN_BLIND.get(paper, {})
    unexpected = {k: v for k, v in uncaught.items() if k not in known}
    assert not unexpected, f"{paper}: ablations caught by no claim (the runs tried): {unexpected}"
    now_caught = sorted(set(known) - set(uncaught))
    assert not now_caught, f"{paper}: {now_caught} are caught now: remove them from KNOWN_BLIND"
    unbuildable = {e["ablation"]: e["errors"] for e in power.entries if e["errors"]}
    assert not unbuildable, f"{paper}: ablations that a config cannot build: {unbuildable}"

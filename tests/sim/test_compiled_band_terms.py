"""The vector_potential band terms (harmonic_ppc, harmonic_lac, harmonic_clamp, normal_damping) in whole runs:
the compiled engine against the numpy reference on Example 2's polar arm with the joint-space u_g model (the
LAC's dominance needs u_g's force through J^-T, which the generic component test's example does not use),
several targets in one batch (per-point partitions), and ablations and readings that change the numerics.
Not here: harmonic_ppc's flat_strength, a step of the static push at Gamma_delta on which the PPC-only rest
point then sits, so that which side of the step an RK4 stage sees is decided by round-off (the two engines
end 2e-9 m apart there, the size of the engines' round-off difference amplified by the step)."""

import numpy as np
import pytest

from pfnav.sim import compiled
from pfnav.sim.simulate import run_numpy
from pfnav.sim.system import build_system
from pfnav.spec.load import load_spec
from tests.conftest import CONFIGS
from tests.sim.test_compiled import _metrics_agree

# behind the rectangle: round the left end, round the right end, and one that starts in Gamma_o's middle
TARGETS = [(1.5, -0.3), (4.2, 0.1), (2.9, -0.5)]


def _specs(overrides=()):
    base = load_spec(CONFIGS / "vector_potential/ex2_full.yaml", ["sim.t_final=30", "sim.dt=0.04",
                                                                   "sim.record_dt=0.04", *overrides])
    return [base.model_copy(update={"controller": base.controller.model_copy(update={"goal": goal})})
            for goal in TARGETS]


@pytest.mark.parametrize("overrides", [
    (),
    ("controller.terms[2].ablate=[flat_strength]", "controller.terms[3].ablate=[band_doubled]",
     "controller.terms[4].ablate=[flat_strength,band_doubled]"),
    ("controller.terms[1].static_profile=barrier", "controller.terms[1].a0=0.2", "controller.terms[2].u_g_scale=1",
     "controller.terms[3].ablate=[everywhere]"),
], ids=["ex2_full", "flat_and_doubled", "barrier_scaled_everywhere"])
def test_example2_runs_agree_between_engines(overrides):
    specs = _specs(overrides)
    want = run_numpy(build_system(specs), specs[0].sim)
    got = compiled.run_batch_compiled(build_system(specs), specs[0].sim)
    for term in ("ppc", "damping"):  # every row enters the band: the terms are exercised
        assert np.min(np.asarray(want.metrics[f"term_active_time.{term}"])) > 0.2, term
    _metrics_agree(want, got)
    for b in range(len(specs)):
        rows = want.result.rows(b)
        np.testing.assert_allclose(got.result.states[rows, b], want.result.states[rows, b], rtol=1e-9, atol=1e-11)

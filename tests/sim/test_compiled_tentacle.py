"""The tentacle arm (plant, gravity compensation, shape PD, repulsion, energy model) on the compiled engine
against the numpy engine: test 2 with fixed-step RK4 through the obstacle's range (the tip passes the point
at t ~ 0.054 s), two placements of the point in one batch."""

import numpy as np

from pfnav.sim import compiled
from pfnav.sim.simulate import run_numpy
from pfnav.sim.system import build_system
from pfnav.spec.load import load_spec
from tests.conftest import CONFIGS
from tests.sim.test_compiled import _metrics_agree


def test_tentacle_test2_rk4_matches_numpy():
    overrides = ["sim.integrator=rk4", "sim.dt=2e-4", "sim.record_dt=2e-3", "sim.t_final=0.06", "figures=[]"]
    base = load_spec(CONFIGS / "tentacle" / "test2.yaml", overrides)
    specs = [load_spec(CONFIGS / "tentacle" / "test2.yaml", [*overrides, f"controller.terms[2].point[0]={x}"])
             for x in (0.095, 0.11)]
    want = run_numpy(build_system(specs), base.sim)
    got = compiled.run_batch_compiled(build_system(specs), base.sim)
    assert np.all(want.metrics["term_peak_control.repulsion"] > 0)  # the repulsion acted in both rows
    _metrics_agree(want, got)

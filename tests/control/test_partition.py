"""The quasi-static partition of Gamma (Gamma_T / Gamma_o) against PPC-only simulations started at rest."""

import copy

import numpy as np

from pfnav.sim.simulate import simulate
from pfnav.sim.system import build_system
from pfnav.spec.load import load_raw, set_path
from pfnav.spec.model import validate_spec
from tests.conftest import CONFIGS


def test_partition_predicts_where_ppc_only_motion_ends():
    """Fig 7's controller (PD + PPC) started at rest at 24 points round the band: those the partition puts
    in Gamma_T reach the target, the others end at the partition's rest point (Fig 7's local minimum)."""
    data, _ = load_raw(CONFIGS / "vector_potential/ex2_ppc.yaml", ["sim.t_final=80", "sim.dt=0.04",
                                                                   "sim.record_dt=0.4"])
    data["expect"], data["figures"] = [], []
    base = validate_spec(copy.deepcopy(data), "ex2_ppc")
    context = build_system([base]).terms[1].context
    loop, parts = context.loop, context.parts
    picks = np.linspace(0, loop.size, 24, endpoint=False).astype(int)
    specs = []
    for k in picks:
        point = copy.deepcopy(data)
        x, y = loop.points[k]
        set_path(point, "initial.theta", float(np.arctan2(y, x)))
        set_path(point, "initial.r", float(np.hypot(x, y)))
        specs.append(validate_spec(point, "ex2_ppc"))
    result = simulate(build_system(specs), specs[0].sim)
    final = result.task_position[-1]
    reached = np.linalg.norm(final - [1.5, -0.3], axis=1) < 0.05
    predicted = parts.target_part[0, picks]
    assert np.mean(reached == predicted) >= 0.9, list(zip(loop.points[picks].round(2), reached, predicted, strict=True))
    trapped = final[~reached]
    np.testing.assert_allclose(trapped[:, 0], loop.points[parts.rest[0], 0], atol=0.1)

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


def test_path_clear_in_blocks_is_the_one_block_answer(monkeypatch):
    """path_clear works through bounded blocks of segments (its memory must not grow with the batch): the
    answer is the same for any block size, in joint space (the arm's straight joint paths) and task space."""
    import pfnav.control.partition as partition
    from pfnav.obstacles.shapes import RectangleSpec

    data, _ = load_raw(CONFIGS / "vector_potential/ex2_ppc.yaml")
    plant = build_system([validate_spec(data, "ex2_ppc")]).plant
    shape = RectangleSpec(xmin=0.6, xmax=6.0, ymin=0.8, ymax=1.2)
    rng = np.random.default_rng(0)
    points = np.stack([rng.uniform(0.5, 6.5, (3, 50)), rng.uniform(1.3, 2.0, (3, 50))], axis=-1)  # above it
    goal = np.array([[1.5, -0.3], [4.0, 0.0], [0.5, 2.0]])
    for space in ("joint", "task"):
        whole = partition.path_clear(plant, shape, points, goal, space)
        monkeypatch.setattr(partition, "PATH_BLOCK", 7 * 40)  # 7 segments per block, a ragged last block
        blocks = partition.path_clear(plant, shape, points, goal, space)
        monkeypatch.undo()
        assert whole.shape == (3, 50) and whole.any() and not whole.all()
        np.testing.assert_array_equal(blocks, whole)

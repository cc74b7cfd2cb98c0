"""vector_potential Example 2 (Figs 6-10): every claim holds on freshly simulated data, the ex2_* configs
share one band and one set of gains, and what the steering derives from the target is what the configs'
comments say. The four target sweeps (Figs 7-10 over 60 targets) run in `pfnav check vector_potential`
(too slow for the test budget)."""

import numpy as np
import pytest
import yaml

from pfnav.runner import reevaluate_claims, run_config

# ex2_full and ex2_ppc are cross-run references (Fig 9 reads Fig 8, Fig 10 reads Fig 7): re-checked at the end.
EX2 = ["ex2_ppc", "ex2_full", "ex2_no_damping", "ex2_no_clamp"]  # the runs the tests below read


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from tests.conftest import CONFIGS

    out = tmp_path_factory.mktemp("ex2")
    done = {name: run_config(CONFIGS / f"vector_potential/{name}.yaml", out=out, workers=1, progress=False,
                             draw=False) for name in EX2}
    for outcome in done.values():
        reevaluate_claims(outcome, out)
    return done


def test_the_runs_claims_pass(outcomes):
    """(Every config's claims: `pfnav check vector_potential`, CI's second step.)"""
    assert all(o.claims for o in outcomes.values())
    assert not [(name, c.claim, c.measured) for name, o in outcomes.items() for c in o.failed_claims]


def test_figures_differ_as_the_paper_says(outcomes):
    full, shaky = outcomes["ex2_full"].metrics, outcomes["ex2_no_damping"].metrics
    assert full["reached"] and not full["collided"] and full["min_clearance"] > 0.02
    assert shaky["heading_variation"] > full["heading_variation"]
    for name in ("ex2_ppc", "ex2_no_clamp"):  # the trapped runs end on the top face, short of the target
        final = outcomes[name].metrics["final_state"]
        assert final["y"] > 1.2 and not outcomes[name].metrics["reached"]


def test_ex2_configs_share_band_and_gains(configs):
    """The band and the gains are repeated in each file (lists are replaced by `extends`): keep them equal,
    and the band's model of u_g equal to the goal term."""
    seen: dict[str, dict] = {}
    for name in EX2:
        terms = yaml.safe_load((configs / f"vector_potential/{name}.yaml").read_text())["controller"]["terms"]
        for term in terms:
            reference = seen.setdefault(term["type"], term)
            assert term == reference, (name, term["type"])
    goal, ppc = seen["pd_goal"], seen["harmonic_ppc"]
    assert ppc["band"]["u_g"] == {"kp": goal["kp"], "space": goal["space"]}
    assert seen["harmonic_clamp"]["a0"] == ppc["a0"]
    assert seen["harmonic_clamp"]["band"] == ppc["band"] == seen["harmonic_lac"]["band"]


def test_derived_partition_at_the_shipped_target(configs):
    """ex2_full's comments: Gamma_o is the top face (+ upper left face), the route goes round the left end,
    xi_r lies on the bottom face above the target; a target at x = 4.5 goes round the right end."""
    from pfnav.sim.system import build_system
    from pfnav.spec.load import load_raw
    from pfnav.spec.model import validate_spec

    specs = []
    for goal in ([1.5, -0.3], [4.5, -0.3]):
        data, _ = load_raw(configs / "vector_potential/ex2_full.yaml", [f"controller.goal=[{goal[0]}, {goal[1]}]"])
        specs.append(validate_spec(data, "ex2_full"))
    context = build_system(specs).terms[2].context
    loop, parts = context.loop, context.parts
    top = (loop.points[:, 1] > 1.2) & (loop.points[:, 0] > 0.6) & (loop.points[:, 0] < 6.0)
    bottom = (loop.points[:, 1] < 0.8) & (loop.points[:, 0] > 0.6) & (loop.points[:, 0] < 6.0)
    assert not parts.target_part[:, top].any() and parts.target_part[:, bottom].all()
    np.testing.assert_allclose(loop.points[parts.xi_r], [[1.5, 0.65], [4.5, 0.65]], atol=0.01)
    rest = loop.points[parts.rest]
    assert abs(rest[0, 0] - 1.43) < 0.05 and rest[0, 1] > 1.2  # Fig 7's local minimum
    at_rest = parts.direction[np.arange(2), parts.rest]
    assert at_rest[0] == 1 and at_rest[1] == -1  # counter-clockwise (left along the top) / clockwise (right)


def test_lac_region_edge_drawn_from_the_band(configs):
    """The figures' Gamma' (V1n = C/2, the LAC region's edge) comes from the config's band: on the middle of
    the top face it lies half a band width (0.15 m) from the face, where the Fig 10 claims put it."""
    from scipy.interpolate import RegularGridInterpolator

    from pfnav.figures.workspace import _lac_bands, _shapes, lac_region_edge
    from pfnav.spec.load import resolve_extends

    config, _ = resolve_extends(configs / "vector_potential/ex2_no_clamp.yaml")
    (name, shape), = _shapes(config)
    (band,) = _lac_bands(config, name, single=True)
    x, y, v1n, level = lac_region_edge(shape, band)
    assert level == 0.5
    distance = np.linspace(0.01, 0.29, 281)  # above the top face (y = 1.2), at x = 3
    profile = RegularGridInterpolator((y, x), v1n)(np.stack([1.2 + distance, np.full_like(distance, 3.0)], axis=1))
    assert abs(distance[np.argmin(np.abs(profile - level))] - 0.15) < 0.005

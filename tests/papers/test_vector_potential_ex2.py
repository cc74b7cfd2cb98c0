"""vector_potential Example 2 (Figs 6-10 and the target sweep): every claim holds on freshly simulated
data, and the ex2_* configs share one band and one set of gains."""

import pytest
import yaml

from pfnav.runner import run_config

# ex2_full before ex2_no_damping: Fig 9's jitter claim reads Fig 8's metrics from the same output root.
EX2 = ["ex2_free", "ex2_ppc", "ex2_full", "ex2_no_damping", "ex2_no_clamp", "ex2_targets_sweep"]


@pytest.fixture(scope="module")
def outcomes(tmp_path_factory):
    from tests.conftest import CONFIGS

    out = tmp_path_factory.mktemp("ex2")
    return {name: run_config(CONFIGS / f"vector_potential/{name}.yaml", out=out, workers=2, progress=False,
                             draw=False) for name in EX2}


@pytest.mark.parametrize("name", EX2)
def test_example2_claims(outcomes, name):
    outcome = outcomes[name]
    assert outcome.claims, "every Example 2 config states at least one claim"
    failed = [(c.claim, c.measured, c.expected) for c in outcome.failed_claims]
    assert not failed


def test_full_goes_round_and_no_damping_is_shakier(outcomes):
    full, shaky = outcomes["ex2_full"].metrics, outcomes["ex2_no_damping"].metrics
    assert full["reached"] and not full["collided"] and full["min_clearance"] > 0
    assert shaky["path_jitter"] > full["path_jitter"]
    # the trapped runs end on the top face, short of the target
    for name in ("ex2_ppc", "ex2_no_clamp"):
        final = outcomes[name].metrics["final_state"]
        assert final["y"] > 1.2 and not outcomes[name].metrics["reached"]


def test_ex2_configs_share_band_and_gains(configs):
    """The band and the gains are repeated in each file (lists are replaced by `extends`): keep them equal."""
    seen: dict[str, dict] = {}
    for name in EX2[1:5]:
        terms = yaml.safe_load((configs / f"vector_potential/{name}.yaml").read_text())["controller"]["terms"]
        for term in terms:
            reference = seen.setdefault(term["type"], term)
            assert term == reference, (name, term["type"])
    assert seen["harmonic_clamp"]["a0"] == seen["harmonic_ppc"]["a0"]
    assert seen["harmonic_clamp"]["band"] == seen["harmonic_ppc"]["band"] == seen["harmonic_lac"]["band"]


def test_lac_region_edge_drawn_from_the_band(configs):
    """The figures' Gamma' (V1n = C/2, the LAC region's edge) comes from the config's band: on the middle of
    the top face it lies half a band width (0.15 m) from the face, where the Fig 10 claims put it."""
    import numpy as np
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

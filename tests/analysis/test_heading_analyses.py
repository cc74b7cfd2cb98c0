import csv

import numpy as np
import pytest

from pfnav.analysis.fixed_points import read_csv
from pfnav.analysis.heading_bifurcation import DistanceBandSpec, DistanceGridSpec, HeadingBifurcationSpec, band_counts
from pfnav.analysis.heading_phase import HeadingPhasePortraitsSpec, PFMPhasePlotsSpec, distance_label
from pfnav.heading.law_spec import HeadingLawSpec, NLADLawSpec
from pfnav.spec.model import validate_spec


class Named:
    name = "test"


def test_band_counts_use_the_open_interval():
    per_d = {0.1: (1, 1), 0.2: (2, 2), 0.3: (2, 2), 0.65: (1, 1), 0.7: (1, 1)}
    assert band_counts(per_d, 0.2, 0.65) == {"n_distances": 1, "min_attractors": 2, "max_attractors": 2,
                                             "min_repellers": 2, "max_repellers": 2}
    assert band_counts(per_d, 5, 6) == {"n_distances": 0}


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_pitchfork_finder_agrees_with_the_formula_for_random_parameters(tmp_path, seed):
    """d* = beta2 ln(beta1/lambda_t) against the finder, random (beta1, beta2, lambda_t), 2 mm grid."""
    rng = np.random.default_rng(seed)
    lambda_t, beta2 = rng.uniform(0.5, 2.0), rng.uniform(0.1, 0.3)
    d_star = rng.uniform(0.45, 0.9)
    nlad = NLADLawSpec(lambda_t=lambda_t, beta2=beta2, beta1=lambda_t * np.exp(d_star / beta2))
    grid = DistanceGridSpec(d_min=d_star - 0.05 + 0.0007, d_max=d_star + 0.05, step=0.002)
    spec = HeadingBifurcationSpec(heading=HeadingLawSpec(law="nlad", nlad=nlad), distances=grid, n_grid=1024)
    metrics = spec.execute(Named, tmp_path)
    assert metrics["pitchfork"]["formula"] == pytest.approx(d_star, rel=1e-12)
    assert metrics["pitchfork"]["formula_error"] < 1e-8, metrics["pitchfork"]
    assert metrics["pitchfork"]["supercritical"] and metrics["pitchfork"]["new_attractors"] == 2
    assert metrics["pitchfork"]["branch_exponent"] == pytest.approx(0.5, abs=0.05)
    assert metrics["thresholds"]["upper"] == pytest.approx(d_star, abs=2e-6)  # bisection on the counts
    assert metrics["regimes"]["sequence"] == "1+1 > 2+2" and not metrics["regimes"]["paper_picture"]
    rows = read_csv(tmp_path / "bifurcation.csv")
    assert set(rows["kind"]) <= {"attractor", "repeller"}


def test_default_ring_regimes_thresholds_and_back(tmp_path):
    """Count-bisected thresholds agree with the slope sign changes at psi_t and pi (two independent routes)."""
    from pfnav.heading.parameters import PAPER_NLAD, back_transition_distance

    spec = HeadingBifurcationSpec(heading=HeadingLawSpec(law="nlad"), n_grid=512,
                                  distances=DistanceGridSpec(d_min=0.1, d_max=1.0, step=0.005))
    m = spec.execute(Named, tmp_path)
    assert m["regimes"] == {"sequence": "1+1 > 2+2 > 1+1", "count": 3, "paper_picture": True}
    assert m["n_transitions"] == 2
    assert m["thresholds"]["lower"] == pytest.approx(m["back"]["measured"], abs=2e-6)
    assert m["back"]["measured"] == pytest.approx(back_transition_distance(PAPER_NLAD, 0.1), abs=1e-8)
    assert m["thresholds"]["upper"] == pytest.approx(m["pitchfork"]["measured"], abs=2e-6)
    assert m["back"]["attractor_at_back"] and m["pitchfork"]["supercritical"]


def test_subcritical_or_missing_pitchfork_is_not_reported_supercritical(tmp_path):
    """No obstacle force (beta1 = 0): no transition at all; a reversed target (lambda_t < 0): psi_t repels."""
    for nlad in (NLADLawSpec(beta1=0.0), NLADLawSpec(lambda_t=-1.0)):
        spec = HeadingBifurcationSpec(heading=HeadingLawSpec(law="nlad", nlad=nlad), n_grid=256,
                                      distances=DistanceGridSpec(d_min=0.1, d_max=1.0, step=0.01))
        m = spec.execute(Named, tmp_path)
        assert not m["pitchfork"]["supercritical"] and not m["regimes"]["paper_picture"]


def test_pfm_linear_bands_and_psi_f(tmp_path):
    spec = HeadingBifurcationSpec(heading=HeadingLawSpec(law="pfm_linear"),
                                  distances=DistanceGridSpec(d_min=0.1, d_max=1.0, step=0.01),
                                  bands=[DistanceBandSpec(name="all", d_min=0, d_max=2)], n_grid=512)
    metrics = spec.execute(Named, tmp_path)
    assert metrics["bands"]["all"]["min_attractors"] == metrics["bands"]["all"]["max_attractors"] == 1
    assert metrics["max_attractor_offset_from_psi_f"] < 1e-9
    assert metrics["transitions"] == []
    rows = read_csv(tmp_path / "bifurcation.csv")
    assert np.all(np.isinf(rows["slope"][rows["kind"] == "repeller"]))  # the jump at psi_F + pi


def test_eq25_violation_is_a_warning(tmp_path, capsys):
    nlad = NLADLawSpec(lambda_t=1.0, beta1=5.0)  # lambda_t << beta1 violated (ratio 5 < 10)
    spec = HeadingPhasePortraitsSpec(heading=HeadingLawSpec(law="nlad", nlad=nlad), distances=[0.5], n_phi=11)
    metrics = spec.execute(Named, tmp_path)
    assert len(metrics["warnings"]) == 1 and "eq 25" in metrics["warnings"][0]
    assert "eq 25" in capsys.readouterr().err


def test_phase_portraits_terms_add_up(tmp_path):
    spec = HeadingPhasePortraitsSpec(heading=HeadingLawSpec(law="nlad"), distances=[1.0, 0.4], n_phi=91)
    metrics = spec.execute(Named, tmp_path)
    assert metrics["at"]["d100cm"]["attractors"] == 1 and metrics["at"]["d40cm"]["attractors"] == 2
    with open(tmp_path / "phase_portraits.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert len(rows) == 2 * 91
    for r in rows:
        assert float(r["target"]) + float(r["obstacle"]) == pytest.approx(float(r["total"]), abs=1e-12)
    assert distance_label(0.65) == "d65cm" and distance_label(0.125) == "d125mm"


def test_fig1_phase_plots(tmp_path):
    metrics = PFMPhasePlotsSpec(psi_f=1.0, n_phi=101).execute(Named, tmp_path)
    assert metrics["eq30"]["attractors"] == 1 and metrics["eq30"]["jumps"] == 1
    assert metrics["eq30"]["attractor_phi"][0] == pytest.approx(1.0, abs=1e-12)
    assert metrics["eq31"]["attractor_slope"][0] == pytest.approx(-1.0, rel=1e-6)
    assert metrics["eq31"]["repellers"] == 1 and metrics["eq31"]["jumps"] == 0


def test_khatib_critical_points_sink_and_saddle(tmp_path):
    spec = validate_spec({"name": "cp", "analysis": {"type": "khatib_critical_points", "goal": [0.7, 0.0],
                                                      "kd": 0.5},
                          "obstacles": [{"shape": {"type": "circle", "center": [0, 0], "radius": 0.1}}]}, "test")
    metrics = spec.analysis.execute(spec, tmp_path)
    assert (metrics["n_sinks"], metrics["n_saddles"], metrics["n_other"]) == (1, 1, 0)
    assert metrics["max_closed_form_deviation"] < 1e-9 and metrics["quadratic_well_deviation"] < 1e-12
    saddle = [p for p in metrics["points"] if p["kind"] == "saddle"][0]
    assert saddle["y"] == pytest.approx(0.0, abs=1e-9) and saddle["x"] < -0.1  # in front of the obstacle
    header = (tmp_path / "critical_points.csv").read_text().splitlines()[0]
    assert header.startswith("x,y,kind,potential_kind")


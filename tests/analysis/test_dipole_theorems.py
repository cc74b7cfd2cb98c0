"""The Theorem 1/2 checks of harmonic_smc are not vacuous: they see the sign of E_r and the line ends."""

import numpy as np

from pfnav.analysis.dipole_theorems import DipoleTheoremsSpec, TheoremCase, case_field


def test_theorem1_check_detects_inflow_when_the_hypothesis_fails():
    """R~ = 3 > D = 1 (goal inside the circle): part of the circle flows toward the obstacle (the paper's
    'sub-area ... where Er is negative'), so the check reports it outside the hypothesis."""
    spec = DipoleTheoremsSpec(cases=[TheoremCase(name="big", D=1.0, radius=3.0)], n_radii=20, n_angles=36)
    metrics, _ = spec._theorem1(spec.cases[0])
    assert metrics["points_in_hypothesis"] == 0
    assert metrics["outside_hypothesis"]["fraction_positive"] < 1.0


def test_theorem1_holds_for_the_static_dipole_and_radial_sign_is_exact():
    spec = DipoleTheoremsSpec(cases=[TheoremCase(name="s", D=6.0)], n_radii=20, n_angles=36)
    metrics, rows = spec._theorem1(spec.cases[0])
    assert metrics["fraction_positive"] == 1.0
    # on the axis behind the obstacle (phi = pi), E_r = rho1/r - 1/(r + D) exactly (rho1 = R/(R + D))
    E, *_ = case_field(np.array([[-0.5, 0.0]]), spec.cases[0], spec.law())
    assert np.isclose(-E[0, 0], 1 / 7 / 0.5 - 1 / 6.5)


def test_theorem2_lines_end_at_the_goal():
    spec = DipoleTheoremsSpec(cases=[TheoremCase(name="c", D=6.0, beta=0.5)], n_starts=4)
    metrics, rows, _ = spec._theorem2(spec.cases[0])
    assert metrics["starts"] > 0 and metrics["fraction_reached"] == 1.0
    ends = np.array([[r[2], r[3]] for r in rows])
    assert np.all(np.linalg.norm(ends - [6.0, 0.0], axis=1) <= 0.0505)

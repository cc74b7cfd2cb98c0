import dataclasses

import numpy as np
import pytest

from pfnav.analysis.fixed_points import counts, find_fixed_points, fixed_points_on_grid, transitions
from pfnav.heading import fields as F
from pfnav.heading.parameters import (
    BETA1,
    BETA2,
    LAMBDA_T,
    PAPER_PFM,
    back_transition_distance,
    derive_dtheta,
    derive_parameters,
    pitchfork_distance,
)
from pfnav.heading.parameters import (
    FOUR_CONES_DTHETA as DTHETA,  # the fitted four-cone alternative on a thin pole (PARAMETERS.md 1-6)
)
from pfnav.heading.parameters import FOUR_CONES_NLAD as PAPER_NLAD

DS = np.round(np.arange(0.1025, 1.5, 0.005), 6)  # never exactly on a threshold


def test_default_ring_on_the_fig2_disc_has_the_papers_regimes():
    """10 sensors, 54 deg cones, 0.1 m disc: 1+1 / 2+2 / 1+1 with the near transition not fitted (0.19 m);
    on a thin pole only the central sensor ever sees it and the near regime disappears."""
    from pfnav.heading.parameters import PAPER_NLAD as RING

    ds = np.round(np.arange(0.1025, 1.0, 0.01), 6)
    c = counts(fixed_points_on_grid(F.nlad_fig2_field(RING, 0.1), ds, n_grid=1024), ds)
    assert all(n == ((1, 1) if d > 0.65 else (2, 2) if d > 0.1905 else (1, 1)) for d, n in c.items()), c
    assert back_transition_distance(RING, obstacle_radius=0.1) == pytest.approx(0.1905, abs=5e-4)
    thin = counts(fixed_points_on_grid(F.nlad_fig2_field(RING, 0.0), ds[:5], n_grid=1024), ds[:5])
    assert set(thin.values()) == {(2, 2)}
    seen = F.fig2_readings(np.array([0.15, 0.5]), RING, obstacle_radius=0.1)
    assert np.isfinite(seen[0, [0, 1, 9]]).all() and np.isinf(seen[1, 1:]).all()


def test_pfm_linear_one_attractor_at_every_distance():
    rows = fixed_points_on_grid(F.pfm_fig2_field(PAPER_PFM, "linear"), DS, n_grid=1024)
    for d in DS:
        r = rows[rows["d"] == d]
        att, rep = r[r["kind"] == "attractor"], r[r["kind"] == "repeller"]
        assert len(att) == 1 and att["slope"][0] == pytest.approx(-PAPER_PFM.k, rel=1e-6)
        fa, fr = F.khatib_fig2_forces(d, PAPER_PFM)
        psi_f = np.arctan2(*(fa + fr)[::-1])
        assert abs(F.wrap_angle(att["phi"][0] - psi_f)) < 1e-10
        # on the circle eq 14 also jumps at psi_F + pi: a sign change reported as a jump repeller
        assert len(rep) == 1 and rep["slope"][0] == np.inf
    # the force reverses where U has its local minimum on the line (0.241 m): the attractor flips 0 -> pi
    att = rows[rows["kind"] == "attractor"]
    assert np.all(np.abs(att["phi"][att["d"] > 0.25]) < 1e-10)
    assert np.all(np.abs(np.abs(att["phi"][att["d"] < 0.24]) - np.pi) < 1e-10)


def test_pfm_sine_one_attractor_one_repeller_slopes():
    rows = fixed_points_on_grid(F.pfm_fig2_field(PAPER_PFM, "sine"), DS, n_grid=1024)
    assert set(counts(rows, DS).values()) == {(1, 1)}
    for d in DS[::7]:
        fa, fr = F.khatib_fig2_forces(d, PAPER_PFM)
        mag = np.hypot(*(fa + fr))
        r = rows[rows["d"] == d]
        np.testing.assert_allclose(np.sort(r["slope"]), [-PAPER_PFM.k * mag, PAPER_PFM.k * mag], rtol=1e-6)
        assert abs(F.wrap_angle(r["phi"][0] - r["phi"][1])) == pytest.approx(np.pi, abs=1e-10)


def test_nlad_counts_per_distance_band():
    rows = fixed_points_on_grid(F.nlad_fig2_field(PAPER_NLAD), DS, n_grid=2048)
    c = counts(rows, DS)
    for d, n in c.items():
        expected = (1, 1) if d > 0.65 else (2, 2) if d > 0.20 else (1, 1)
        assert n == expected, (d, n)
    assert [(t[0] <= 0.2 <= t[1], t[0] <= 0.65 <= t[1]) for t in transitions(rows, DS)] == [
        (True, False), (False, True)]
    near = rows[rows["d"] == DS[0]]  # 10 cm: turn back (attractor at pi), the obstacle direction repels
    assert {(round(abs(p), 9), k) for p, k in zip(near["phi"], near["kind"], strict=True)} == {
        (0.0, "repeller"), (round(np.pi, 9), "attractor")}
    mid = rows[rows["d"] == 0.4025]
    att = mid[mid["kind"] == "attractor"]
    assert att["phi"][0] == pytest.approx(-att["phi"][1], abs=1e-9) and 0.3 < abs(att["phi"][0]) < 2.5


def test_derived_parameters_reproduce_thresholds():
    assert pitchfork_distance(BETA1, BETA2, LAMBDA_T) == pytest.approx(0.65, abs=1e-12)
    assert back_transition_distance(PAPER_NLAD) == pytest.approx(0.20, abs=1e-4)
    assert np.rad2deg(derive_dtheta(0.2, LAMBDA_T, BETA1, BETA2, 0.2)) == pytest.approx(88.75, abs=0.01)
    p = derive_parameters(d_pitchfork=0.5, d_back=0.15, beta2=0.15)
    assert back_transition_distance(p) == pytest.approx(0.15, abs=1e-7)
    assert pitchfork_distance(p.beta1, p.beta2, p.lambda_t) == pytest.approx(0.5)
    assert DTHETA == pytest.approx(np.deg2rad(88.75))
    assert F.check_relaxation_hierarchy(LAMBDA_T, BETA1, c1=10.0, c2=260.0) == []


def test_fine_pitchfork_location():
    ds = np.linspace(0.6490, 0.6510, 21) + 5e-6
    rows = fixed_points_on_grid(F.nlad_fig2_field(PAPER_NLAD), ds, n_grid=1024)
    (t,) = transitions(rows, ds)
    assert t[0] <= 0.65 <= t[1] and t[2] == (2, 2) and t[3] == (1, 1)


def test_terms_add_up_and_batching_conventions():
    phi = np.linspace(-np.pi, np.pi, 37)
    d = np.array([0.15, 0.4, 0.9])
    terms = F.nlad_fig2_terms(np.broadcast_to(phi, (3, 37)), d, PAPER_NLAD)
    assert terms.total.shape == (3, 37)
    np.testing.assert_allclose(terms.total, terms.target + terms.obstacle)
    for b in range(3):
        one = F.nlad_fig2_terms(phi, d[b], PAPER_NLAD)
        np.testing.assert_allclose(terms.obstacle[b], one.obstacle, rtol=1e-13)
        np.testing.assert_allclose(F.nlad_fig2_terms(phi, np.full(37, d[b]), PAPER_NLAD).total, one.total)
    np.testing.assert_allclose(terms.target[0], -LAMBDA_T * np.sin(phi), atol=1e-15)
    # only the central sensor sees a thin pole, d_1 = d: the obstacle term is one eq-18 forcelet
    lam, sig = F.nlad_lambda(0.4, BETA1, BETA2), F.nlad_sigma(0.4, DTHETA, 0.2)
    np.testing.assert_allclose(terms.obstacle[1], F.forcelet(phi, 0.0, lam, sig), rtol=1e-12)
    for law in ("linear", "sine"):
        t = F.pfm_fig2_terms(np.broadcast_to(phi, (3, 37)), d, PAPER_PFM, law)
        np.testing.assert_allclose(t.total, t.target + t.obstacle, atol=1e-12)
    fa, fr = F.khatib_fig2_forces(0.2, PAPER_PFM)
    s = F.pfm_sine_terms(phi, fa, fr, 2.0)
    ftot = fa + fr
    np.testing.assert_allclose(s.total, -2.0 * np.hypot(*ftot) * np.sin(phi - np.arctan2(ftot[1], ftot[0])),
                               atol=1e-12)


def test_sensor_readings():
    r = F.fig2_readings(np.array([0.1, 0.5]), PAPER_NLAD)
    np.testing.assert_allclose(r[:, 0], [0.1, 0.5])
    assert np.all(np.isinf(r[:, 1:]))
    wall = F.fig2_readings(0.3, PAPER_NLAD, obstacle_radius=np.inf)
    beta = np.pi / 2 - DTHETA / 2
    np.testing.assert_allclose(wall[[0, 1, 3]], [0.3, 0.5 / np.cos(beta) - 0.2, 0.5 / np.cos(beta) - 0.2])
    assert np.isinf(wall[2]) and np.isinf(F.fig2_readings(0.3, PAPER_NLAD, max_range=0.2)[0])


def test_forcelet_images_and_principal():
    lam, sig = 3.0, 0.9
    x = np.linspace(-np.pi + 1e-9, np.pi, 2001)
    img, pri = F.forcelet(x, 0.0, lam, sig), F.forcelet(x, 0.0, lam, sig, periodic="principal")
    inner = np.abs(x) < 2.0
    np.testing.assert_allclose(img[inner], pri[inner], atol=1e-4 * lam)
    assert F.forcelet(np.pi, 0.0, lam, sig) == pytest.approx(0.0, abs=1e-12)  # smooth, periodic
    jump = pri[-1] - F.forcelet(-np.pi + 1e-12, 0.0, lam, sig, periodic="principal")
    assert jump == pytest.approx(2 * lam * np.pi * np.exp(-np.pi**2 / (2 * sig**2)), rel=1e-9)
    with pytest.raises(ValueError):
        F.forcelet(x, 0.0, lam, sig, periodic="nope")
    # with principal wrapping the spurious jump attractor at the back shows up between 0.232 and 0.964 m
    pri_p = dataclasses.replace(PAPER_NLAD, periodic="principal")
    pts = find_fixed_points(lambda p: F.nlad_fig2_terms(p, 0.8, pri_p).total)
    assert any(q.is_jump and q.kind == "attractor" for q in pts)


def test_eq30_eq31_and_polar_pfm():
    phi = np.linspace(-np.pi, np.pi, 9)
    np.testing.assert_allclose(F.eq30_rate(phi, 0.5, 2.0, wrap=False), -2.0 * (phi - 0.5))
    np.testing.assert_allclose(F.eq31_rate(phi, 0.5, 2.0), -2.0 * np.sin(phi - 0.5))
    pts = find_fixed_points(lambda p: F.eq31_rate(p, 0.5, 2.0))
    assert [(round(q.phi, 9), q.kind, round(q.slope, 6)) for q in pts] == [
        (round(0.5 - np.pi, 9), "repeller", 2.0), (0.5, "attractor", -2.0)]
    F0, psi, kd = 1.7, 0.3, 0.8
    dphi, dv = F.pfm_polar_rhs(psi, F0 / kd, F0, psi, kd)
    assert dphi == pytest.approx(0.0) and dv == pytest.approx(0.0)
    np.testing.assert_allclose(F.pfm_polar_eigenvalues(psi, F0 / kd, F0, psi, kd), [-kd, -kd], atol=1e-12)
    rng = np.random.default_rng(3)
    for _ in range(10):
        ph, v = rng.uniform(-np.pi, np.pi), rng.uniform(0.1, 3)
        J = F.pfm_polar_jacobian(ph, v, F0, psi, kd)
        np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(J).astype(complex)),
                                   np.sort_complex(F.pfm_polar_eigenvalues(ph, v, F0, psi, kd)), atol=1e-9)
        h = 1e-6
        num = np.array([(np.array(F.pfm_polar_rhs(ph + h, v, F0, psi, kd)) -
                         np.array(F.pfm_polar_rhs(ph - h, v, F0, psi, kd))) / (2 * h),
                        (np.array(F.pfm_polar_rhs(ph, v + h, F0, psi, kd)) -
                         np.array(F.pfm_polar_rhs(ph, v - h, F0, psi, kd))) / (2 * h)]).T
        np.testing.assert_allclose(J, num, atol=1e-6)


def test_velocity_and_hierarchy_checker():
    assert F.velocity_rate(1.0, 1.0, 1.0, 2.0, 3.0) == 0.0
    assert F.velocity_rate(0.0, 1.0, 0.5, 2.0, 4.0) == pytest.approx(4.0)
    warnings = F.check_relaxation_hierarchy(lambda_t=1.0, beta1=5.0, c1=2.0, c2=20.0)
    assert len(warnings) == 3 and all("eq 25" in w for w in warnings)
    assert "beta1 << c2" in warnings[1]


def test_parameters_md_is_the_module_docstring():
    from pathlib import Path

    import pfnav.heading.parameters as module

    md = (Path(module.__file__).parent / "PARAMETERS.md").read_text()
    assert module.__doc__.strip() in md

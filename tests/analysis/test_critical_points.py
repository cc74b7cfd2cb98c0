import numpy as np
import pytest

from pfnav.analysis.critical_points import (
    analyse_point,
    classify_flow,
    damped_eigenvalues,
    damped_eigenvalues_closed_form,
    find_critical_points,
    flow_jacobian,
)

BOX = ((-1.5, 1.3), (-1.2, 1.4))  # asymmetric so that 0 is not a grid node


def sorted_c(z):
    z = np.asarray(z, dtype=complex)
    return z[np.lexsort((np.round(z.imag, 6), np.round(z.real, 6)))]


@pytest.mark.parametrize("k,kd", [(2.0, 1.0), (0.5, 3.0), (4.0, 0.3)])
def test_quadratic_well_roots_of_characteristic_polynomial(k, kd):
    (cp,) = find_critical_points(lambda x, y: 0.5 * k * (x**2 + y**2), BOX, kd=kd)
    assert abs(cp.x) < 1e-8 and abs(cp.y) < 1e-8
    assert cp.kind == "sink" and cp.potential_kind == "minimum"
    roots = np.roots([1.0, kd, k]).astype(complex)  # s^2 + kd s + k = 0, each root double
    np.testing.assert_allclose(sorted_c(cp.eigenvalues), sorted_c(np.repeat(roots, 2)), atol=1e-6)
    np.testing.assert_allclose(np.sort_complex(cp.eigenvalues**2 + kd * cp.eigenvalues + k), 0, atol=1e-6)


def test_saddle_has_exactly_one_positive_real_eigenvalue():
    kd = 0.7
    (cp,) = find_critical_points(lambda x, y: 0.5 * (x**2 - y**2), BOX, kd=kd)
    assert cp.kind == "saddle" and cp.potential_kind == "saddle"
    pos = cp.eigenvalues[cp.eigenvalues.real > 0]
    assert len(pos) == 1 and abs(pos[0].imag) < 1e-9
    assert pos[0].real == pytest.approx((-kd + np.sqrt(kd**2 + 4)) / 2, rel=1e-6)


def test_critical_damping_double_eigenvalue():
    k = 3.0
    kd = 2 * np.sqrt(k)
    (cp,) = find_critical_points(lambda x, y: 0.5 * k * ((x - 0.2) ** 2 + (y + 0.1) ** 2), BOX, kd=kd)
    assert cp.x == pytest.approx(0.2, abs=1e-8) and cp.y == pytest.approx(-0.1, abs=1e-8)
    np.testing.assert_allclose(cp.eigenvalues, -kd / 2, atol=1e-6)  # defective: splitting ~ sqrt(eps)


def test_maximum_is_a_saddle_of_the_flow_and_kd_zero_is_not_hyperbolic():
    (cp,) = find_critical_points(lambda x, y: -0.5 * (x**2 + 2 * y**2), BOX, kd=1.0)
    assert cp.potential_kind == "maximum" and cp.kind == "saddle"
    assert np.sum(cp.eigenvalues.real > 0) == 2 and np.sum(cp.eigenvalues.real < 0) == 2  # eq 13 (ii)
    cp0 = analyse_point(lambda x, y: 0.5 * (x**2 + y**2), 0.0, 0.0, kd=0.0)
    assert cp0.kind == "non-hyperbolic" and np.allclose(cp0.eigenvalues.real, 0, atol=1e-6)  # (i), kd = 0


def test_closed_form_eqs_12_13_match_eigvals():
    rng = np.random.default_rng(7)
    for _ in range(20):
        A, C, B = rng.normal(size=3) * 3
        kd = rng.uniform(0, 4)
        H = np.array([[A, B], [B, C]])
        assert flow_jacobian(H, kd).shape == (4, 4)
        np.testing.assert_allclose(sorted_c(damped_eigenvalues(H, kd)),
                                   sorted_c(damped_eigenvalues_closed_form(A, B, C, kd)), atol=1e-9)


def test_double_well_finds_all_points_and_dedupes():
    U = lambda x, y: (x**2 - 1) ** 2 + 0.5 * y**2  # noqa: E731
    grad = lambda x, y: np.stack([4 * x * (x**2 - 1), y], axis=-1)  # noqa: E731
    hess = lambda x, y: np.array([[12 * x**2 - 4, 0.0], [0.0, 1.0]])  # noqa: E731
    for kwargs in ({}, {"grad": grad, "hess": hess}):
        pts = find_critical_points(U, ((-2, 2), (-2, 2)), kd=1.0, n_grid=60, **kwargs)
        assert [(round(p.x, 8), round(p.y, 8), p.kind) for p in pts] == [
            (-1.0, 0.0, "sink"), (0.0, 0.0, "saddle"), (1.0, 0.0, "sink")]
        assert pts[1].value == pytest.approx(1.0) and pts[0].value == pytest.approx(0.0, abs=1e-12)


def test_classify_flow():
    assert classify_flow(np.array([-1, -2 + 1j, -2 - 1j, -0.1])) == "sink"
    assert classify_flow(np.array([1, 2])) == "source"
    assert classify_flow(np.array([1j, -1j, -1, -1])) == "non-hyperbolic"

"""The harmonic dipole of harmonic_smc: gradient, collision cone (eqs 14-17), radius (eqs 19-20), blending."""

import numpy as np
import pytest

from pfnav.fields.harmonic_dipole import (
    DipoleLaw,
    collision_cone,
    dipole_field,
    in_collision_cone,
    radius_gradient_term,
    security_radius,
    time_varying_field,
)
from pfnav.fields.obstacle_blend import blend, blend_weights

GOAL = np.array([0.0, 0.0])
CENTRE = np.array([-4.0, 1.0])


def potential(p, radius, D):
    """Eq 18 at fixed R~: U = R/(R+D) ln(R/delta1) - ln(1/delta0)."""
    d0 = np.linalg.norm(p - GOAL, axis=-1)
    d1 = np.linalg.norm(p - CENTRE, axis=-1)
    return radius / (radius + D) * np.log(radius / d1) - np.log(1 / d0)


def test_dipole_field_is_minus_gradient_of_eq18():
    rng = np.random.default_rng(1)
    points = rng.uniform(-8, 3, (50, 2))
    D = np.linalg.norm(CENTRE - GOAL)
    E = dipole_field(points, GOAL, CENTRE, 1.5, D)
    h = 1e-6
    grad = np.stack([(potential(points + [h, 0], 1.5, D) - potential(points - [h, 0], 1.5, D)) / (2 * h),
                     (potential(points + [0, h], 1.5, D) - potential(points - [0, h], 1.5, D)) / (2 * h)], axis=1)
    np.testing.assert_allclose(E, -grad, rtol=1e-5, atol=1e-7)


def test_radius_gradient_term_is_the_derivative_through_R_of_r():
    """E2 (eq 26) = -d/dr [R~(r)/(R~(r)+D) ln(R~(r)/r)] - (the fixed-R~ part), R~ = R + h/(r beta)."""
    R, h, beta, D = 1.0, 2.0, 0.4, 5.0

    def g(r, radius):
        return radius / (radius + D) * np.log(radius / r)

    r = np.linspace(0.6, 9.0, 30)
    radius = R + h / (r * beta)
    step = 1e-6
    total = -(g(r + step, R + h / ((r + step) * beta)) - g(r - step, R + h / ((r - step) * beta))) / (2 * step)
    fixed = -(g(r + step, radius) - g(r - step, radius)) / (2 * step)
    np.testing.assert_allclose(radius_gradient_term(r, radius, D, beta, h), total - fixed, rtol=1e-5)
    assert np.all(radius_gradient_term(r, radius, D, beta, h)[r < radius] > 0)


def test_collision_cone_components_and_eq16():
    robot = np.array([[0.0, 0.0]])
    # obstacle straight ahead (+x), coming at the robot: V_r < 0, V_theta = 0 -> in the cone.
    r, vr, vt = collision_cone(robot, np.array([[1.0, 0.0]]), np.array([5.0, 0.0]), np.array([-0.5, 0.0]))
    assert r[0] == pytest.approx(5.0) and vr[0] == pytest.approx(-1.5) and vt[0] == pytest.approx(0.0)
    assert in_collision_cone(r, vr, vt, 1.0)[0]
    # relative velocity mostly sideways: outside the cone (|V_theta| > R |V_r| / sqrt(r^2 - R^2)).
    r, vr, vt = collision_cone(robot, np.array([[0.0, 0.0]]), np.array([5.0, 0.0]), np.array([-0.2, 1.0]))
    assert vr[0] == pytest.approx(-0.2) and vt[0] == pytest.approx(1.0)
    assert not in_collision_cone(r, vr, vt, 1.0)[0]


def test_security_radius_cases():
    R, R_max, h = 1.0, 20.0, 2.0
    r = np.array([5.0, 5.0, 5.0, 0.2, 0.1])
    vr = np.array([0.3, -0.6, -1.0, -0.6, -0.6])  # receding, then approaching
    vt = np.array([0.4, 0.8, 0.0, 0.8, 0.8])
    LAW = DipoleLaw(R=R, R_max=R_max, h=h)
    radius, beta, approaching, grown = security_radius(r, vr, vt, LAW)
    np.testing.assert_array_equal(approaching, vr < 0)
    assert radius[0] == R and not grown[0]  # V_r >= 0: R~ = R (eq 20)
    assert beta[1] == pytest.approx(0.8) and radius[1] == pytest.approx(1.0 + 2.0 / (5.0 * 0.8)) and grown[1]
    assert radius[2] == R_max and not grown[2]  # beta = 0: heading at each other, saturates at Rbar
    assert radius[3] == pytest.approx(1.0 + 2.0 / (0.2 * 0.8)) and grown[3]  # 13.5 < Rbar
    assert radius[4] == R_max and not grown[4]  # 1 + 2/(0.1 * 0.8) = 26 > Rbar: saturated
    assert np.all((radius >= R) & (radius <= R_max))
    # A frozen branch continues each branch's formula: "grown" at a point where V_r > 0 still gives R + h/(r beta).
    frozen, *_ = security_radius(r, vr, vt, LAW, branch=(np.ones(5, bool), np.ones(5, bool)))
    assert frozen[0] == pytest.approx(1.0 + 2.0 / (5.0 * 0.8)) and frozen[1] == radius[1]
    receding, *_ = security_radius(r, vr, vt, LAW, branch=(np.zeros(5, bool), np.zeros(5, bool)))
    np.testing.assert_array_equal(receding, R)


def test_time_varying_field_radial_component_positive_inside_circle():
    """Theorem 1 on a ring of points inside R~, for a moving obstacle with V_r < 0."""
    angles = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    for rr in (0.3, 0.8, 1.2):
        points = CENTRE + rr * np.column_stack([np.cos(angles), np.sin(angles)])
        robot_velocity = np.tile([1.0, 0.0], (len(points), 1))
        E, info = time_varying_field(points, robot_velocity, GOAL, CENTRE, np.array([0.3, -0.2]), DipoleLaw())
        inside = info["r"] < info["radius"]
        radial = np.sum(E * (points - CENTRE), axis=1) / info["r"]
        assert np.all(radial[inside] > 0)


def test_blend_picks_the_nearest_and_weights_linearly():
    d = np.array([[3.0, 1.0, 1.5], [0.0, 5.0, 0.4]])
    np.testing.assert_allclose(blend_weights(d, 0.0), [[0, 1, 0], [1, 0, 0]])
    np.testing.assert_allclose(blend_weights(d, 1.0), [[0, 1, 0.5], [1, 0, 0.6]])
    fields = np.array([[[1.0, 0.0], [0.0, 1.0], [0.0, -1.0]]] * 2)
    chosen, mu = blend(fields, d, 1.0)
    np.testing.assert_allclose(chosen[0], [0.0, 0.5 / 1.5])
    np.testing.assert_allclose(chosen[1], [1.0 / 1.6, -0.6 / 1.6])


def test_blend_with_a_frozen_nearest_obstacle_continues_its_weights():
    d = np.array([[3.0, 1.0, 1.5]])
    # obstacle 2 measured from obstacle 1's d (the ordering of an earlier instant): mu = 1 - 0.5/1
    np.testing.assert_allclose(blend_weights(d, 1.0, nearest=np.array([1])), [[0, 1, 0.5]])
    np.testing.assert_allclose(blend_weights(d, 1.0, nearest=np.array([2])), [[0, 1.5, 1.0]])
    np.testing.assert_allclose(blend_weights(d, 0.0, nearest=np.array([2])), [[0, 0, 1]])

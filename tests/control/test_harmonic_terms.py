"""The harmonic steering terms of vector_potential Example 2 on the Example-2 rectangle (point-mass plant,
so the generalized force IS the task-space force): shapes, directions, zero outside the band, the clamp
split, and the polar arm's J^T mapping."""

import numpy as np
import pytest

from pfnav.control.base import World
from pfnav.control.harmonic_clamp import HarmonicClampSpec
from pfnav.control.harmonic_lac import HarmonicLACSpec
from pfnav.control.harmonic_ppc import HarmonicPPCSpec
from pfnav.control.normal_damping import NormalDampingSpec
from pfnav.obstacles.motion import StaticSpec
from pfnav.obstacles.obstacle import Obstacle
from pfnav.obstacles.shapes import RectangleSpec
from pfnav.plants.point_mass_2d import PointMass2DSpec
from pfnav.plants.polar_arm import PolarArmSpec

BAND = {"width": 0.3, "spacing": 0.05, "xi_r": (1.5, 0.8), "xi_n": (3.0, 1.2), "clamp_ends": ((0.6, 0.8), (6.0, 0.8))}
RECT = RectangleSpec(xmin=0.6, xmax=6.0, ymin=0.8, ymax=1.2)


def world(n, plant_spec=None):
    plant_spec = plant_spec or PointMass2DSpec()
    plant = plant_spec.build([plant_spec] * n)
    return World(plant=plant, goal=np.zeros((n, 2)), obstacles=[Obstacle("rect", RECT, StaticSpec())])


def states(points, velocities):
    return np.hstack([np.asarray(points, float), np.asarray(velocities, float)])


def term(spec, n):
    return spec.build([spec] * n, world(n))


# top face mid band, bottom face mid band, left face, far outside, inside the obstacle
POINTS = [(3.0, 1.35), (3.0, 0.65), (0.45, 1.0), (3.0, 2.0), (3.0, 1.0)]
NORMALS = np.array([(0, 1), (0, -1), (-1, 0), (0, 0), (0, 0)], float)


def test_ppc_pushes_out_and_is_zero_off_the_band():
    ppc = term(HarmonicPPCSpec(band=BAND, a0=1.0, a1=2.0), len(POINTS))
    at_rest = ppc(0.0, states(POINTS, np.zeros((5, 2))))
    assert at_rest.shape == (5, 2)
    along = np.sum(at_rest * NORMALS, axis=1)
    assert np.all(along[:3] > 0) and np.allclose(at_rest[:3] / np.linalg.norm(at_rest[:3], axis=1)[:, None],
                                                 NORMALS[:3], atol=1e-3)
    np.testing.assert_allclose(np.linalg.norm(at_rest[:2], axis=1), 0.5, atol=0.02)  # a0 V2n, V2n ~ 1/2 mid-band
    assert np.all(at_rest[3:] == 0)
    approaching = ppc(0.0, states(POINTS, -0.5 * NORMALS))  # alpha_1 = a0 + a1 |q'_n| grows with the speed
    np.testing.assert_allclose(np.linalg.norm(approaching[:2], axis=1), 0.5 * (1 + 2 * 0.5), atol=0.03)


def test_lac_is_tangent_flows_toward_xi_r_and_vanishes_beyond_gamma_prime():
    lac = term(HarmonicLACSpec(band=BAND, gain=1.5, profile="inner"), 4)
    near = [(2.0, 1.25), (4.0, 1.25), (0.55 - 0.0, 1.0), (3.0, 1.45)]  # inside Gamma' x2, left face, outer half
    u = lac(0.0, states(near, np.zeros((4, 2))))
    assert u[0, 0] < 0 and abs(u[0, 1]) < 1e-3 * abs(u[0, 0])  # left of xi_n: flows left along the top
    assert u[1, 0] > 0  # right of xi_n: flows right
    assert u[2, 1] < 0 and abs(u[2, 0]) < 1e-2  # left face: down, toward the bottom face and xi_r
    assert np.all(u[3] == 0)  # beyond Gamma' the `inner` profile is zero
    np.testing.assert_allclose(np.linalg.norm(u[0]), 1.5 * (2 * (1 - 0.05 / 0.3) - 1), atol=0.05)
    eq9 = term(HarmonicLACSpec(band=BAND, gain=1.5, profile="eq9"), 4)(0.0, states(near, np.zeros((4, 2))))
    assert np.linalg.norm(eq9[3]) > 0.3  # eq 9's V2t = min(1, 2 V1n/C) acts in the outer half too


def test_damping_opposes_the_normal_velocity_only():
    damping = term(NormalDampingSpec(band=BAND, gain=2.0), 5)
    velocity = np.array([(0.3, -0.5), (0.4, 0.5), (0.5, 0.2), (0.0, -1.0), (0.0, -1.0)])
    u = damping(0.0, states(POINTS, velocity))
    normal_speed = np.sum(velocity * NORMALS, axis=1)
    assert np.all(np.sum(u[:3] * NORMALS[:3], axis=1) * normal_speed[:3] < 0)  # opposes
    assert np.all(np.abs(np.sum(u[:3] * NORMALS[:3][:, ::-1], axis=1)) < 1e-3)  # nothing tangential
    assert np.all(u[3:] == 0)
    tangential = damping(0.0, states(POINTS, NORMALS[:, ::-1]))  # moving along the face: no damping
    assert np.abs(tangential).max() < 1e-3


def test_clamp_pulls_in_over_the_trapping_part_only():
    n = 3
    pts = [(3.0, 1.45), (3.0, 1.25), (3.0, 0.55)]  # top outer half, top inner half, bottom (Gamma_T)
    rest = states(pts, np.zeros((n, 2)))
    ppc = term(HarmonicPPCSpec(band=BAND, a0=1.0, a1=0.0), n)(0.0, rest)
    clamp = term(HarmonicClampSpec(band=BAND, a0=1.0), n)(0.0, rest)
    total = ppc + clamp
    assert total[0, 1] < 0  # outer half over Gamma_o: V2n_c < 0, pulled toward the obstacle
    assert total[1, 1] > 0  # near Gamma: still pushed out, so the rest point lies inside Gamma'
    assert np.abs(clamp[2]).max() < 0.05 * np.abs(ppc[2]).max()  # bottom face barely affected


def test_terms_map_to_joint_torques_with_the_jacobian_transpose():
    arm = PolarArmSpec()
    w = world(1, arm)
    spec = HarmonicPPCSpec(band=BAND, a0=1.0)
    state = np.array([[np.arctan2(1.35, 3.0), np.hypot(3.0, 1.35), 0.0, 0.0]])
    tau = spec.build([spec], w)(0.0, state)
    J = w.plant.jacobian(state)[0]
    force = np.linalg.solve(J.T, tau[0])
    assert force[1] > 0 and abs(force[0]) < 1e-3 * force[1]


def test_bad_band_and_missing_fields_are_rejected():
    with pytest.raises(ValueError, match="greater than 0"):
        HarmonicPPCSpec(band={"width": 0.0})
    with pytest.raises(ValueError, match="xi_r and xi_n"):
        HarmonicLACSpec(band={"width": 0.3, "xi_r": (1.5, 0.8)})
    with pytest.raises(ValueError, match="LAC needs"):
        HarmonicLACSpec(band={"width": 0.3, "spacing": 0.05}).build(None, world(1))
    with pytest.raises(ValueError, match="clamp needs"):
        HarmonicClampSpec(band={"width": 0.3, "spacing": 0.05}).build(None, world(1))


def test_plateau_profile_and_the_lac_dominating_u_g():
    """`plateau`: full strength inside Gamma' but for the ramp, zero at and beyond it. With `dominate = 1` the
    LAC's tangential force is gain + u_g's pull back along the face (u_g: a task PD toward a goal)."""
    from pfnav.control.harmonic_lac import lac_profile

    np.testing.assert_allclose(lac_profile(np.array([1.0, 0.7, 0.55, 0.5, 0.2]), 1.0, "plateau", 0.2),
                               [1.0, 1.0, 0.5, 0.0, 0.0])
    band = {**BAND, "u_g": {"kp": 1.0, "space": "task"}}
    spec = HarmonicLACSpec(band=band, gain=0.5, dominate=1.0, profile="plateau")
    w = world(1)
    w.goal[:] = [5.0, 1.25]  # u_g pulls right along the top face, the LAC (left of xi_n) flows left
    u = spec.build([spec], w)(0.0, states([(2.0, 1.25)], [(0.0, 0.0)]))
    np.testing.assert_allclose(u[0], [-(0.5 + 3.0), 0.0], atol=0.05)

"""The attractor_dynamics ablations (issue 18) change exactly the ingredient they name, component by component.

Which claim each one fails is measured on the paper's configs (configs/attractor_dynamics/README.md); here
each ablated component is compared with the equation it breaks."""

import numpy as np
import pytest

from pfnav.analysis.critical_points import hessian_fd
from pfnav.analysis.khatib_critical_points import disc_hessian, khatib_potential
from pfnav.control.base import World
from pfnav.control.khatib import KhatibAttractiveSpec, KhatibRepulsiveSpec
from pfnav.control.nlad_heading import NLADHeadingSpec, NLADVelocitySpec
from pfnav.control.pfm_heading import PFMHeadingSpec, PFMSpeedSpec
from pfnav.heading.fields import forcelet, nlad_terms
from pfnav.obstacles.motion import StaticSpec
from pfnav.obstacles.obstacle import Obstacle
from pfnav.obstacles.shapes import CircleSpec
from pfnav.plants.heading_robot import HeadingRobotSpec
from pfnav.plants.point_mass_2d import PointMass2DSpec

POLE = Obstacle("pole", CircleSpec(center=(0.0, 0.0), radius=0.1), StaticSpec())


def heading_world(batch=1, goal=(1.5, 0.0)):
    return World(plant=HeadingRobotSpec().build(), goal=np.tile(goal, (batch, 1)), obstacles=[POLE])


def point_world(plant, goal=(1.0, 0.0)):
    return World(plant=plant, goal=np.array([goal]), obstacles=[POLE])


def test_unknown_ablation_is_refused():
    with pytest.raises(ValueError, match="unknown ablation"):
        NLADHeadingSpec(ablate=["sigma"])


def test_sigma_without_robot_term_is_half_the_cone():
    """Eq 20 without R/(R + d): sigma = dtheta/2 for every reading (the forcelet of eq 18 with that width)."""
    params = NLADHeadingSpec(ablate=["sigma_without_robot_term"]).law_params(25.0, 0.2, 1.0)
    phi, d = np.linspace(-np.pi, np.pi, 9), np.array([0.15])
    got = nlad_terms(phi, 0.0, np.array([0.3]), d, params).obstacle
    want = forcelet(phi, 0.3, 25.0 * np.exp(-0.15 / 0.2), params.dtheta / 2)
    np.testing.assert_allclose(got, want, rtol=1e-12)
    full = nlad_terms(phi, 0.0, np.array([0.3]), d, NLADHeadingSpec().law_params(25.0, 0.2, 1.0)).obstacle
    assert np.max(np.abs(full - want)) > 0.1  # the robot term matters at 15 cm


@pytest.mark.parametrize("name, check", [
    ("obstacle_sign", lambda p: p.obstacle_sign == -1.0),
    ("target_sign", lambda p: p.lambda_t == -1.0),
    ("no_distance_decay", lambda p: not p.distance_decay),
])
def test_nlad_law_ablations_reach_the_parameters(name, check):
    assert check(NLADHeadingSpec(ablate=[name]).law_params(25.0, 0.2, 1.0))


def test_no_distance_decay_gives_full_strength_to_every_seen_obstacle():
    params = NLADHeadingSpec(ablate=["no_distance_decay"]).law_params(25.0, 0.2, 1.0)
    far = nlad_terms(np.array([0.1]), 0.0, np.array([0.0, 1.0]), np.array([1.0, np.inf]), params).obstacle
    near = nlad_terms(np.array([0.1]), 0.0, np.array([0.0, 1.0]), np.array([0.01, np.inf]), params).obstacle
    assert np.isfinite(far).all() and far[0] > 0
    # the same strength beta1 far and near; only sigma (eq 20) still depends on d
    assert far[0] == pytest.approx(forcelet(0.1, 0.0, 25.0, np.arctan(np.tan(params.dtheta / 2) + 0.2 / 1.2)))
    assert near[0] > 0


def test_target_direction_relative_changes_the_rate_off_axis():
    """psi_t in the robot frame: the same as the world frame only at heading 0."""
    state = np.array([[-1.0, 0.5, 0.7, 0.0]])  # the pole 0.99 m away, outside every reading that matters
    world = heading_world()
    plain = NLADHeadingSpec(beta1=0.0).build(None, world)(0.0, state)
    relative = NLADHeadingSpec(beta1=0.0, ablate=["target_direction_relative"]).build(None, world)(0.0, state)
    psi_t = np.arctan2(-0.5, 2.5)
    assert plain[0, 0] == pytest.approx(-np.sin(0.7 - psi_t))
    assert relative[0, 0] == pytest.approx(-np.sin(0.7 - (psi_t - 0.7)))


@pytest.mark.parametrize("ablate, obstacle_factor, target_factor", [
    ([], 1.0, 1.0), (["no_obstacle_term"], 0.0, 1.0), (["obstacle_term_sign"], -1.0, 1.0),
    (["no_target_term"], 1.0, 0.0)])
def test_eq24_ablations(ablate, obstacle_factor, target_factor):
    spec = NLADVelocitySpec(c1=10.0, c2=260.0, psi_dot_max=0.5, v_max=0.1, ablate=ablate)
    term = spec.build(None, heading_world())
    state = np.array([[-0.45, 0.0, 0.0, 0.09]])  # rim 0.15 m from the pole
    v_tar, v_obs, w = (x[0] for x in term.desired(0.0, state))
    want = -target_factor * 10.0 * (1 - w) * (0.09 - v_tar) - obstacle_factor * 260.0 * w * (0.09 - v_obs)
    assert v_obs < v_tar and w > 0.4  # the obstacle term binds here
    assert term(0.0, state)[0, 1] == pytest.approx(want)


def test_point_mass_unit_mass_and_no_damping():
    state, control = np.array([[0.0, 0.0, 1.0, -2.0]]), np.array([[4.0, 2.0]])
    base = PointMass2DSpec(mass=2.0, damping=0.5)
    np.testing.assert_allclose(base.build().derivative(0, state, control)[0, 2:], [2.0 - 0.5, 1.0 + 1.0])
    unit = base.model_copy(update={"ablate": ("unit_mass",)}).build()
    np.testing.assert_allclose(unit.derivative(0, state, control)[0, 2:], [4.0 - 0.5, 2.0 + 1.0])
    free = base.model_copy(update={"ablate": ("no_damping",)}).build()
    np.testing.assert_allclose(free.derivative(0, state, control)[0, 2:], [2.0, 1.0])


def test_khatib_attractive_ablations():
    plant = PointMass2DSpec().build()
    state = np.array([[-1.0, 0.0, 0.0, 0.0]])  # 3 m from the goal (2, 0)
    world = point_world(plant, goal=(2.0, 0.0))
    np.testing.assert_allclose(KhatibAttractiveSpec(xi=1.0).build(None, world)(0, state), [[3.0, 0.0]])
    flipped = KhatibAttractiveSpec(xi=1.0, ablate=["sign"]).build(None, world)(0, state)
    np.testing.assert_allclose(flipped, [[-3.0, 0.0]])
    conic = KhatibAttractiveSpec(xi=1.0, ablate=["conic"]).build(None, world)(0, state)
    np.testing.assert_allclose(conic, [[1.0, 0.0]])


@pytest.mark.parametrize("ablate, factor", [
    ([], (1 / 0.2 - 1 / 0.5) / 0.2**2), (["no_inverse_square"], 1 / 0.2 - 1 / 0.5),
    (["no_d0_offset"], 1 / 0.2**3), (["sign"], -(1 / 0.2 - 1 / 0.5) / 0.2**2)])
def test_khatib_repulsive_ablations(ablate, factor):
    plant = PointMass2DSpec().build()
    state = np.array([[-0.3, 0.0, 0.0, 0.0]])  # d = 0.2 m from the pole's surface, normal -x
    force = KhatibRepulsiveSpec(eta=0.02, d0=0.5, ablate=ablate).build(None, point_world(plant))(0, state)
    np.testing.assert_allclose(force, [[-0.02 * factor, 0.0]], rtol=1e-6)


def test_pfm_heading_arctan_loses_the_back_half_plane():
    """Next to the pole F points back (psi_F = pi); arctan(f2/f1) reads it as 0, straight at the pole."""
    state = np.array([[-0.35, 0.0, 0.5, 0.1]])  # rim 0.05 m from the pole: repulsion dominates
    world = heading_world()
    plain = PFMHeadingSpec(law="linear", robot_radius=0.2).build(None, world)(0, state)[0, 0]
    arctan = PFMHeadingSpec(law="linear", robot_radius=0.2,
                            ablate=["force_direction_arctan"]).build(None, world)(0, state)[0, 0]
    assert plain == pytest.approx(-(0.5 - np.pi))
    assert arctan == pytest.approx(-0.5)


def test_pfm_heading_no_force_magnitude_and_unwrapped():
    state = np.array([[-2.0, 0.0, 0.5, 0.1]])  # beyond d0: F = F_a = (3.5, 0), psi_F = 0
    world = heading_world()
    sine = PFMHeadingSpec(law="sine", robot_radius=0.2).build(None, world)(0, state)[0, 0]
    unit = PFMHeadingSpec(law="sine", robot_radius=0.2, ablate=["no_force_magnitude"]).build(None, world)(0, state)
    assert sine == pytest.approx(-3.5 * np.sin(0.5)) and unit[0, 0] == pytest.approx(-np.sin(0.5))
    turned = np.array([[-2.0, 0.0, 5.0, 0.1]])
    wrapped = PFMHeadingSpec(law="linear").build(None, world)(0, turned)[0, 0]
    raw = PFMHeadingSpec(law="linear", ablate=["unwrapped_difference"]).build(None, world)(0, turned)[0, 0]
    assert wrapped == pytest.approx(-(5.0 - 2 * np.pi)) and raw == pytest.approx(-5.0)


def test_pfm_speed_ablations():
    state = np.array([[-2.0, 0.0, np.pi / 3, 1.0]])  # F = (3.5, 0)
    world = heading_world()
    plain = PFMSpeedSpec(kd=1.0, robot_radius=0.2).build(None, world)(0, state)[0, 1]
    assert plain == pytest.approx(3.5 * 0.5 - 1.0)
    assert PFMSpeedSpec(kd=1.0, robot_radius=0.2, ablate=["no_damping"]).build(None, world)(0, state)[0, 1] == \
        pytest.approx(3.5 * 0.5)
    assert PFMSpeedSpec(kd=1.0, robot_radius=0.2, ablate=["no_projection"]).build(None, world)(0, state)[0, 1] == \
        pytest.approx(3.5 - 1.0)


def test_heading_robot_clockwise_mirrors_y():
    state = np.array([[0.0, 0.0, np.pi / 2, 2.0]])
    out = HeadingRobotSpec(ablate=["heading_clockwise"]).build().derivative(0.0, state, np.zeros((1, 2)))
    np.testing.assert_allclose(out[0, :2], [0.0, -2.0], atol=1e-15)


def test_disc_hessian_matches_finite_differences():
    """The closed-form Hessian of the trap scene's U against central differences, away from critical points."""
    discs = [((0.0, 0.25), 0.1), ((0.0, -0.25), 0.1)]
    obstacles = [Obstacle(f"d{i}", CircleSpec(center=c, radius=r), StaticSpec()) for i, (c, r) in enumerate(discs)]
    U = khatib_potential(obstacles, np.array([1.2, 0.0]), 1.0, 0.02, 0.5, robot_radius=0.2)
    for point in [(-0.5, 0.05), (-0.6, -0.2), (0.4, 0.6)]:
        np.testing.assert_allclose(hessian_fd(U, *point, step=1e-5),
                                   disc_hessian(point, discs, 1.0, 0.02, 0.5, 0.2), rtol=1e-5, atol=1e-6)

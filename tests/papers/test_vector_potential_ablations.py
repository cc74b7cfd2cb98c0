"""vector_potential's declared ablations (issue 18) change exactly the ingredient they name, checked on the
built components against the equations written out here; the analyses that let claims see the plant
(eq20_reference) and the shakiness over the motion (motion_metrics) against closed forms."""

import numpy as np
import pytest

from pfnav.analysis.eq20_reference import eq20_path
from pfnav.analysis.motion_metrics import motion_shake
from pfnav.plants.point_mass_1d import PointMass1DSpec
from pfnav.plants.polar_arm import PolarArmSpec

STATE = np.array([[0.4, 2.0, 0.3, -0.5]])  # theta, r, theta', r'
CONTROL = np.array([[0.7, -0.2]])  # tau, F


def _eq20(coriolis, centrifugal, inertia):
    theta, r, w, v = STATE[0]
    return np.array([w, v, (CONTROL[0, 0] - coriolis) / inertia, CONTROL[0, 1] + centrifugal])


@pytest.mark.parametrize("ablation, expected", [
    ((), _eq20(2 * 2.0 * -0.5 * 0.3, 2.0 * 0.3**2, 2.0**2)),
    (("coriolis",), _eq20(0.0, 2.0 * 0.3**2, 2.0**2)),
    (("coriolis_printed",), _eq20(2 * 2.0 * 0.3, 2.0 * 0.3**2, 2.0**2)),
    (("coriolis_sign",), _eq20(-2 * 2.0 * -0.5 * 0.3, 2.0 * 0.3**2, 2.0**2)),
    (("centrifugal",), _eq20(2 * 2.0 * -0.5 * 0.3, 0.0, 2.0**2)),
    (("inertia",), _eq20(2 * 2.0 * -0.5 * 0.3, 2.0 * 0.3**2, 1.0)),
])
def test_polar_arm_ablations_change_their_term_of_eq20(ablation, expected):
    plant = PolarArmSpec(ablate=ablation).build()
    np.testing.assert_allclose(plant.derivative(0.0, STATE, CONTROL)[0], expected, rtol=1e-12)


def test_point_mass_printed_half_halves_the_control():
    plant = PointMass1DSpec(ablate=("printed_half",)).build()
    assert plant.derivative(0.0, np.array([[0.0, 0.0]]), np.array([[1.0]]))[0, 1] == pytest.approx(0.5)


def test_every_vector_potential_component_declares_ablations():
    from pfnav.registry import lookup

    for kind, name in [("plant", "polar_arm"), ("plant", "point_mass_1d"), ("term", "harmonic_ppc"),
                       ("term", "harmonic_lac"), ("term", "harmonic_clamp"), ("term", "normal_damping"),
                       ("constraint", "position_bound"), ("constraint", "velocity_bound")]:
        assert lookup(kind, name).ablations, (kind, name)


BAND = {"width": 0.3, "spacing": 0.02, "C": 1.0, "u_g": {"kp": 0.5, "space": "joint"}}


def _term(configs, term: dict):
    """The built term ``term`` (with ex2_full's rectangle, target and plant), and the plant."""
    from pfnav.sim.system import build_system
    from pfnav.spec.load import load_raw
    from pfnav.spec.model import validate_spec

    data, _ = load_raw(configs / "vector_potential/ex2_full.yaml", [])
    data["controller"]["terms"] = [data["controller"]["terms"][0], {"band": BAND, **term}]
    system = build_system([validate_spec(data, "ex2_full")])
    return system.terms[1], system.plant


def _task_force(configs, term: dict, state):
    """The term's task-space force (J^-T of its generalized force)."""
    built, plant = _term(configs, term)
    generalized = built(0.0, state)
    return np.linalg.solve(np.swapaxes(plant.jacobian(state), 1, 2), generalized[..., None])[..., 0][0]


def _state_at(x, y, vx=0.0, vy=0.0):
    theta, r = np.arctan2(y, x), np.hypot(x, y)
    jacobian = PolarArmSpec().build().jacobian(np.array([[theta, r, 0.0, 0.0]]))[0]
    rates = np.linalg.solve(jacobian, [vx, vy])
    return np.array([[theta, r, rates[0], rates[1]]])


@pytest.mark.parametrize("name, spec", [
    ("harmonic_ppc", {"a0": 1.0, "a1": 2.5}),
    ("harmonic_lac", {"gain": 1.5, "profile": "plateau"}),  # with dominance alpha_2 follows the flipped Q_t
    ("harmonic_clamp", {"a0": 1.0}),
    ("normal_damping", {"gain": 2.0}),
])
def test_reversed_band_terms_point_the_other_way(configs, name, spec):
    state = _state_at(3.0, 1.32, vy=-0.2)  # above the top face, 0.12 m out (inside Gamma'), moving in
    plain = _task_force(configs, {"type": name, **spec}, state)
    flipped = _task_force(configs, {"type": name, "ablate": ["reversed"], **spec}, state)
    assert np.linalg.norm(plain) > 1e-3
    np.testing.assert_allclose(flipped, -plain, atol=1e-9)


def test_ppc_gain_ablations_drop_their_part_of_alpha_1(configs):
    state = _state_at(3.0, 1.32, vy=-0.2)
    force = {a: _task_force(configs, {"type": "harmonic_ppc", "a0": 1.0, "a1": 2.5, "ablate": list(a)}, state)[1]
             for a in [(), ("no_static_gain",), ("no_speed_gain",), ("flat_strength",)]}
    # on the top face Q_n = +y: alpha_1 V2n = (a0 + a1 |q'_n|) V2n, the parts add
    assert force[()] == pytest.approx(force[("no_static_gain",)] + force[("no_speed_gain",)], rel=1e-9)
    v2n = force[("no_speed_gain",)] / 1.0
    assert 0.5 < v2n < 1.0  # 0.12 m from the face: inside Gamma'
    assert force[("flat_strength",)] == pytest.approx(force[()] / v2n, rel=1e-9)


def test_band_doubled_widens_the_ppc_band(configs):
    state = _state_at(3.0, 1.6)  # 0.4 m above the top face: outside the 0.3 m band, inside 0.6 m
    assert np.allclose(_task_force(configs, {"type": "harmonic_ppc"}, state), 0.0)
    assert _task_force(configs, {"type": "harmonic_ppc", "ablate": ["band_doubled"]}, state)[1] > 0.0


def test_eq20_reference_is_fourth_order_against_pfnav_rk4(tmp_path, configs):
    """The eq20_reference check's tolerance rests on RK4's O(dt^4): halving dt divides the deviation by ~16."""
    from pfnav.runner import run_config

    deviation = []
    for dt in (0.04, 0.02):
        outcome = run_config(configs / "vector_potential/ex2_free.yaml",
                             [f"sim.dt={dt}", f"sim.record_dt={dt}", "sim.t_final=30"], out=tmp_path / str(dt),
                             progress=False, draw=False)
        deviation.append(outcome.metrics["eq20_reference"]["max_deviation"])
    assert 10 < deviation[0] / deviation[1] < 25, deviation
    assert deviation[1] < 1e-7


def test_eq20_reference_keeps_the_free_arm_at_its_energy_balance():
    """The independent integration itself: with kp = kd = 0 eq 20 conserves T = M (r'^2 + r^2 theta'^2) / 2."""
    t = np.linspace(0.0, 5.0, 51)
    from scipy.integrate import solve_ivp

    from pfnav.analysis.eq20_reference import eq20_closed_loop

    solution = solve_ivp(eq20_closed_loop(1.0, 0.0, 0.0, (1.0, 0.0)), (0, 5), [0.0, 1.0, 0.5, 0.3], t_eval=t,
                         rtol=1e-11, atol=1e-12, method="DOP853")
    theta, r, w, v = solution.y
    energy = 0.5 * (v**2 + r**2 * w**2)
    np.testing.assert_allclose(energy, energy[0], rtol=1e-9)
    assert eq20_path(1.0, 0.5, 3.0, (1.5, -0.3), [0.785, 2.83, 0.0, 0.0], t).shape == (51, 2)


def test_motion_shake_is_the_centripetal_acceleration_and_ignores_rest():
    """A circle at speed v, radius R (a_n = v^2 / R), then rest: the rest changes neither measure."""
    R, v = 2.0, 0.5
    t = np.linspace(0.0, 20.0, 4001)
    moving = np.stack([R * np.cos(v * t / R), R * np.sin(v * t / R)], axis=1)
    rest = np.repeat(moving[-1:], 4000, axis=0)
    long_t = np.concatenate([t, t[-1] + np.linspace(0.005, 20.0, 4000)])
    short = motion_shake(t, moving, 0.01)
    long = motion_shake(long_t, np.concatenate([moving, rest]), 0.01)
    assert short["jitter"] == pytest.approx(v**2 / R, rel=1e-3)
    assert long["jitter"] == pytest.approx(short["jitter"], rel=1e-3)
    assert long["normal_impulse"] == pytest.approx(v**2 / R * 20.0, rel=2e-3)


def test_damping_ablations_only_add_damping(configs):
    """Why no claim can kill normal_damping's band_doubled and flat_strength (configs/vector_potential/README.md):
    both make u_d = -V (q'^T Q) Q stronger wherever it acted and widen (band_doubled) or keep its support, and
    the paper's one statement about it (Fig 9: without it the path is shakier) is one-sided in its strength."""
    term = {"type": "normal_damping", "gain": 2.0}
    for x, y in [(3.0, 1.25), (3.0, 1.32), (3.0, 1.45), (0.5, 1.0), (2.0, 0.6)]:  # 5, 12, 25, 10, 20 cm out
        state = _state_at(x, y, vx=0.1, vy=-0.2)
        plain = np.linalg.norm(_task_force(configs, term, state))
        assert plain > 1e-3
        for ablation in ("band_doubled", "flat_strength"):
            ablated = np.linalg.norm(_task_force(configs, {**term, "ablate": [ablation]}, state))
            assert ablated >= plain - 1e-3, (x, y, ablation, ablated, plain)  # 1e-3: the two grids' interpolation
    state = _state_at(3.0, 1.6, vy=-0.2)  # 0.4 m out: beyond delta, inside 2 delta
    assert np.allclose(_task_force(configs, term, state), 0.0)
    assert np.linalg.norm(_task_force(configs, {**term, "ablate": ["band_doubled"]}, state)) > 0.1

"""Work-energy balance (pfnav/analysis/energy.py): the energies against closed forms, the balance within its
tolerance on exact dynamics, and far outside it when a term of the equations of motion is dropped."""

import math

import numpy as np
import pytest

from pfnav.analysis.energy import TentacleEnergy, energy_check, energy_model
from pfnav.plants.point_mass_1d import PointMass1D
from pfnav.plants.polar_arm import PolarArm
from pfnav.plants.tentacle_arm import TentacleArmSpec
from pfnav.plants.unicycle_dynamic import UnicycleDynamic
from pfnav.sim.simulate import simulate
from pfnav.sim.system import build_system
from pfnav.spec.model import validate_spec

KEYS = ("energy_residual", "energy_tolerance", "energy_balance", "energy_scale")


def _balance(spec: dict) -> dict:
    """The energy metrics of point 0 of a spec run through the engine's MetricStream."""
    spec = validate_spec({"name": "energy", **spec}, "test.yaml")
    result = simulate(build_system([spec]), spec.sim)
    columns = result._metric_columns
    return {**{k: float(columns[k][0]) for k in KEYS}, "result": result}


def test_free_damped_oscillator_balances_its_dissipation():
    """m x'' = -k x - m c x' (point_mass_2d's damping c declared as dissipation, the spring a control term):
    the trajectory is the closed form and E - E(0) = int (x'.u - m c |x'|^2) dt within the tolerance."""
    m, c, k = 2.0, 0.5, 3.0
    run = _balance({"plant": {"type": "point_mass_2d", "mass": m, "damping": c},
                    "controller": {"goal": [0.0, 0.0], "terms": [{"type": "pd_goal", "kp": k, "kd": 0.0}]},
                    "initial": {"x": 1.0}, "sim": {"t_final": 10.0, "dt": 1e-3, "record_dt": 1e-2}})
    w0, zeta = math.sqrt(k / m), c / (2 * math.sqrt(k / m))
    wd = w0 * math.sqrt(1 - zeta**2)
    t = 10.0
    x_exact = math.exp(-zeta * w0 * t) * (math.cos(wd * t) + zeta * w0 / wd * math.sin(wd * t))
    assert run["result"].states[-1, 0, 0] == pytest.approx(x_exact, abs=1e-9)
    assert run["energy_balance"] <= 1.0
    assert run["energy_residual"] < 1e-4  # the trapezoid rule at record_dt = 10 ms, O(record_dt^2)


def test_frictionless_polar_arm_conserves_energy_and_flies_straight():
    """No force on the polar arm: the gripper moves on a straight line at constant speed (a free particle),
    its energy M |p'|^2 / 2 is constant."""
    run = _balance({"plant": {"type": "polar_arm", "mass": 1.5},
                    "initial": {"theta": 0.0, "r": 1.0, "theta_dot": 0.5, "r_dot": 0.2},
                    "sim": {"t_final": 4.0, "dt": 1e-3, "record_dt": 1e-2}})
    x, y = run["result"].outputs[-1, 0]
    assert (x, y) == (pytest.approx(1.0 + 0.2 * 4.0, abs=1e-9), pytest.approx(0.5 * 4.0, abs=1e-9))
    assert run["energy_residual"] < 1e-10
    assert run["energy_balance"] <= 1.0


def _polar_without(term: str):
    def derivative(self, t, state, control):
        theta_dot, r, r_dot = state[:, 2], state[:, 1], state[:, 3]
        m = self.mass
        coriolis = 0.0 if term == "coriolis" else 2 * m * r * r_dot * theta_dot
        centrifugal = 0.0 if term == "centrifugal" else m * r * theta_dot**2
        theta_ddot = (control[:, 0] - coriolis) / (m * r**2)
        r_ddot = (control[:, 1] + centrifugal) / m
        return np.stack([theta_dot, r_dot, theta_ddot, r_ddot], axis=1)

    return derivative


POLAR_PD = {"plant": {"type": "polar_arm", "mass": 1.0},
            "controller": {"goal": [0.5, 1.2], "terms": [{"type": "pd_goal", "kp": 2.0, "kd": 1.0}]},
            "initial": {"theta": 0.3, "r": 1.0, "theta_dot": 0.8, "r_dot": -0.3},
            "sim": {"t_final": 6.0, "dt": 1e-3, "record_dt": 1e-2}}


def test_controlled_polar_arm_balances_the_work_of_its_control():
    run = _balance(POLAR_PD)
    assert run["energy_balance"] <= 1.0


@pytest.mark.parametrize("term", ["coriolis", "centrifugal"])
def test_dropping_a_velocity_term_of_the_polar_arm_breaks_the_balance(monkeypatch, term):
    """Eq 20 without 2 M r r' theta' (Coriolis) or without M r theta'^2 (centrifugal): E computed from the
    gripper's velocity no longer follows the control's work."""
    monkeypatch.setattr(PolarArm, "derivative", _polar_without(term))
    run = _balance(POLAR_PD)
    assert run["energy_balance"] > 10, run


def test_a_stray_half_in_the_point_mass_breaks_the_balance(monkeypatch):
    """vector_potential's printed x'' + ... = u/2: the mass then moves as if it had 2 m."""
    monkeypatch.setattr(PointMass1D, "derivative", lambda self, t, s, u: np.stack([s[:, 1], u[:, 0] / (2 * self.mass)],
                                                                                 axis=1))
    run = _balance({"plant": {"type": "point_mass_1d"}, "initial": {"x": 1.0},
                    "controller": {"goal": [0.0], "terms": [{"type": "pd_goal", "kp": 1.0, "kd": 0.6}]},
                    "sim": {"t_final": 20.0, "dt": 1e-3, "record_dt": 1e-2}})
    assert run["energy_balance"] > 10, run


UNICYCLE = {"plant": {"type": "unicycle_dynamic", "mass": 9.0, "inertia": 11.0, "Nt_amplitude": 0.5,
                      "Nt_frequency": 1.0, "Nr_amplitude": 0.5, "Nr_frequency": 2.0},
            "initial": {"vC": 1.0, "omega": 0.3}, "sim": {"t_final": 10.0, "dt": 1e-2, "record_dt": 5e-2}}


def test_unicycle_balances_the_declared_disturbances():
    """No control: the energy m vC^2/2 + J omega^2/2 changes by the disturbances' work only (eqs 2-3)."""
    run = _balance(UNICYCLE)
    assert run["energy_balance"] <= 1.0
    assert run["energy_scale"] == pytest.approx(0.5 * 9.0 + 0.5 * 11.0 * 0.09, rel=0.2)


def test_a_unicycle_with_the_wrong_inertia_breaks_the_balance(monkeypatch):
    plain = UnicycleDynamic.derivative

    def heavier_turning(self, t, state, control):
        rate = plain(self, t, state, control)
        return np.concatenate([rate[:, :4], rate[:, 4:] / 2], axis=1)

    monkeypatch.setattr(UnicycleDynamic, "derivative", heavier_turning)
    assert _balance(UNICYCLE)["energy_balance"] > 10


def test_tentacle_energy_closed_forms():
    """The rods' energy (built from the kinematics, not from the plant's mass matrix): a straight arm
    hanging along gravity has V = -rho g l^2 / 2; turning rigidly at rate W about its base it has
    T = W^2 rho l l^2/3 / 2 (eq 11's rods; + D^2/16 under the plant's rotary_inertia); and any state agrees
    with the plant's own M-based energy."""
    n, rho, length, d, g = 5, 0.07, 0.8, 0.05, 9.81
    plant = TentacleArmSpec(segments=n, length=length, density=rho, diameter=d, gravity=g,
                            gravity_direction=(0.0, -1.0, 0.0)).build()
    model = energy_model(plant)
    assert isinstance(model, TentacleEnergy)
    hanging = np.concatenate([np.full(n, np.pi), np.zeros(3 * n)])[None]  # u = (0, -1, 0): along gravity
    assert model.potential(hanging)[0] == pytest.approx(-rho * g * length**2 / 2, rel=1e-12)
    w = 0.7
    turning = np.concatenate([np.full(n, 0.4), np.full(n, 0.2), np.full(n, w), np.zeros(n)])[None]  # theta' only
    spin = w * math.cos(0.2)  # |u'| of a rod at elevation q turning about the vertical at theta' = w
    assert model.kinetic(turning)[0] == pytest.approx(0.5 * spin**2 * rho * length * length**2 / 3, rel=1e-12)
    thick = TentacleArmSpec(segments=n, length=length, density=rho, diameter=d, gravity=g,
                            gravity_direction=(0.0, -1.0, 0.0), ablate=("rotary_inertia",)).build()
    assert energy_model(thick).kinetic(turning)[0] == pytest.approx(
        0.5 * spin**2 * rho * length * (length**2 / 3 + d**2 / 16), rel=1e-12)
    states = np.random.default_rng(0).normal(size=(6, 4 * n))
    assert np.allclose(model.kinetic(states), plant.kinetic_energy(states), rtol=1e-12, atol=0)
    assert np.allclose(model.potential(states), plant.potential_energy(states), rtol=1e-12, atol=1e-15)


HANGING_CHAIN = {"plant": {"type": "tentacle_arm", "segments": 4, "gravity_direction": [0.0, -1.0, 0.0]},
                 "initial": {**{f"theta_{k}": 2.6 for k in range(1, 5)}, **{f"q_{k}": 0.2 for k in range(1, 5)},
                             "theta_dot_1": 0.5},
                 "sim": {"t_final": 1.0, "dt": 2e-4, "record_dt": 2e-3}}


def test_a_swinging_hanging_chain_conserves_energy():
    run = _balance(HANGING_CHAIN)
    assert run["energy_balance"] <= 1.0
    assert run["energy_residual"] < 1e-6


@pytest.mark.parametrize("ablation", [["coriolis", "centrifugal"], ["coriolis"], ["inertia_coupling"],
                                      ["inertia_x10"], ["gravity_sign"], ["point_masses"]])
def test_a_broken_tentacle_breaks_the_balance(ablation):
    """The plant's declared ablations of eqs 9-12 (pfnav.plants.tentacle_arm), each caught by the balance."""
    run = _balance({**HANGING_CHAIN, "plant": {**HANGING_CHAIN["plant"], "ablate": ablation}})
    assert run["energy_balance"] > 10, run


def test_a_tentacle_with_gravity_reversed_or_point_masses_breaks_the_balance(monkeypatch):
    """Two readings the tentacle's reviewers tried: the gravity torque's sign flipped, and point masses at
    the rods' centres instead of uniform rods (the h^2/12 of the rods' moment of inertia dropped)."""
    from pfnav.plants.tentacle_arm import TentacleArm

    plain_gravity = TentacleArm.gravity_torque
    monkeypatch.setattr(TentacleArm, "gravity_torque", lambda self, state: -plain_gravity(self, state))
    assert _balance(HANGING_CHAIN)["energy_balance"] > 10
    monkeypatch.setattr(TentacleArm, "gravity_torque", plain_gravity)
    plain_init = TentacleArm.__init__

    def point_masses(self, *args, **kwargs):
        plain_init(self, *args, **kwargs)
        self.C = self.C - self.mass * self.h**2 / 12 * np.eye(self.segments)
        self.C2 = np.tile(self.C, (2, 2))

    monkeypatch.setattr(TentacleArm, "__init__", point_masses)
    assert _balance(HANGING_CHAIN)["energy_balance"] > 10


def test_points_that_stop_early_keep_their_own_balance():
    """A batch whose points stop at the goal at different times: each point's balance counts its own rows."""
    specs = [validate_spec({"name": "x", "plant": {"type": "point_mass_1d"}, "initial": {"x": x0},
                            "controller": {"goal": [0.0], "goal_tolerance": 0.05,
                                           "terms": [{"type": "pd_goal", "kp": 1.0, "kd": 2.0}]},
                            "sim": {"t_final": 20.0, "dt": 1e-3, "record_dt": 1e-2, "stop_at_goal": True,
                                    "goal_speed_tolerance": 0.05}}, "x.yaml") for x0 in (0.3, 2.0)]
    result = simulate(build_system(specs), specs[0].sim)
    columns = result._metric_columns
    assert result.final_time[0] < result.final_time[1] < 20.0
    assert np.all(columns["energy_balance"] <= 1.0)
    assert np.all(columns["energy_scale"] > 0)


def test_the_check_claim_reads_the_balance():
    claim = energy_check(over="all")
    spec = validate_spec({"name": "x", "plant": {"type": "point_mass_1d"}, "expect": [claim]}, "x.yaml")
    assert (spec.expect[0].kind, spec.expect[0].metric, spec.expect[0].value) == ("check", "energy_balance", 1.0)


def test_plants_without_mass_have_no_energy_model():
    from pfnav.plants.heading_robot import HeadingRobotSpec

    assert energy_model(HeadingRobotSpec().build()) is None


def test_balance_on_the_closed_form_oscillator_with_sampled_or_exact_work():
    """x = cos t, v = -sin t under u = -x (m = 1): fed the exact samples, the trapezoid rule's residual is
    within its Richardson estimate (1/3 of it: the rule is second order), and with the exact work
    W = (sin t)^2 / 2 passed in (what an integrator accumulating it would give) the residual vanishes."""
    from types import SimpleNamespace

    from pfnav.analysis.energy import EnergyBalance

    plant = PointMass1D(np.array([1.0]))
    t = np.linspace(0.0, 10.0, 1001)
    sim = SimpleNamespace(integrator="rk4", dt=1e-3, rtol=0.0)
    sampled, exact = (EnergyBalance(energy_model(plant), sim, t, 1) for _ in range(2))
    for i, time in enumerate(t):
        state = np.array([[math.cos(time), -math.sin(time)]])
        sampled.update(i, state, -state[:, :1], None)
        exact.update(i, state, -state[:, :1], None, work=np.array([0.5 * math.sin(time) ** 2]))
    trapezoid, closed = sampled.columns(), exact.columns()
    assert trapezoid["energy_balance"][0] == pytest.approx(1 / 3, rel=0.01)
    assert 1e-6 < trapezoid["energy_residual"][0] < 1e-4  # ~ T dt^2 / 12 of the power's curvature
    assert closed["energy_residual"][0] < 1e-15
    assert closed["energy_omega"][0] == pytest.approx(1.0, rel=1e-3)  # the oscillator's own frequency

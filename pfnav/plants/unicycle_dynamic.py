"""Dynamic unicycle (harmonic_smc eqs 1-3): kinematics x' = vC cos phi, y' = vC sin phi, phi' = omega (eq 1)
driven by a traction force and a rotational torque through tau_t = m vC' + N_t (eq 2), tau_r = J omega' + N_r
(eq 3).

The mass m and inertia J are the *true* plant values (the paper's bounds (4): m, J in [9, 11] about a
nominal 10; the controller never sees them). N_t, N_r lump "additional dynamics and external disturbances"
(bound (5)); the paper's simulation uses sinusoids of amplitude 0.5 N and 0.5 N m, so here
N(t) = amplitude * sin(frequency * t + phase), frequency in rad/s (not given by the paper: a config choice).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import NonNegativeFloat, PositiveFloat

from pfnav.arrays import namespace
from pfnav.plants.base import PlantSpec
from pfnav.plants.vehicle import PlanarVehicle
from pfnav.registry import register


@register("plant", "unicycle_dynamic")
class UnicycleDynamicSpec(PlantSpec):
    """Unicycle with force/torque inputs, uncertain m and J and sinusoidal disturbances (eqs 1-3)."""

    type: Literal["unicycle_dynamic"] = "unicycle_dynamic"
    mass: PositiveFloat = 10.0  # m [kg], eq 2 (true value; nominal 10, bounds [9, 11])
    inertia: PositiveFloat = 10.0  # J [kg m^2], eq 3
    Nt_amplitude: NonNegativeFloat = 0.0  # [N]
    Nt_frequency: NonNegativeFloat = 1.0  # [rad/s]
    Nt_phase: float = 0.0  # [rad]
    Nr_amplitude: NonNegativeFloat = 0.0  # [N m]
    Nr_frequency: NonNegativeFloat = 1.0  # [rad/s]
    Nr_phase: float = 0.0  # [rad]

    state_names = ("x", "y", "phi", "vC", "omega")
    ablations = {
        "no_Nt": "eq 2 without N_t: vC' = tau_t / m",
        "no_Nr": "eq 3 without N_r: omega' = tau_r / J",
        "disturbance_sign": "eqs 2-3 with +N: vC' = (tau_t + N_t)/m, omega' = (tau_r + N_r)/J",
        "unit_mass": "eq 2 without m: vC' = tau_t - N_t",
        "unit_inertia": "eq 3 without J: omega' = tau_r - N_r",
        "kinematics_mirrored": "eq 1 with y' = -vC sin(phi) (the heading measured clockwise)",
    }
    batch_fields = ("mass", "inertia", "Nt_amplitude", "Nt_frequency", "Nt_phase", "Nr_amplitude",
                    "Nr_frequency", "Nr_phase")

    def build(self, batch=None, world=None) -> UnicycleDynamic:
        plant = UnicycleDynamic(**{name: self.stacked(batch, name) for name in self.batch_fields})
        plant.ablate = frozenset(self.ablate)
        return plant


class UnicycleDynamic(PlanarVehicle):
    state_names = ("x", "y", "phi", "vC", "omega")
    control_names = ("tau_t", "tau_r")

    def __init__(self, mass, inertia, Nt_amplitude, Nt_frequency, Nt_phase, Nr_amplitude, Nr_frequency, Nr_phase):
        self.mass, self.inertia = np.asarray(mass, float), np.asarray(inertia, float)
        self.Nt = tuple(np.asarray(a, float) for a in (Nt_amplitude, Nt_frequency, Nt_phase))
        self.Nr = tuple(np.asarray(a, float) for a in (Nr_amplitude, Nr_frequency, Nr_phase))

    def disturbances(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """``(N_t(t), N_r(t))``, each ``(B,)``."""
        (at, wt, pt), (ar, wr, pr) = self.Nt, self.Nr
        xp = namespace(t, at, ar)
        return at * xp.sin(wt * t + pt), ar * xp.sin(wr * t + pr)

    ablate: frozenset = frozenset()

    def derivative(self, t, state, control):
        xp = namespace(state, control)
        off = self.ablate
        phi, v, omega = state[:, 2], state[:, 3], state[:, 4]
        n_t, n_r = self.disturbances(t)
        sign = 1.0 if "disturbance_sign" in off else -1.0
        n_t = 0.0 * n_t if "no_Nt" in off else n_t
        n_r = 0.0 * n_r if "no_Nr" in off else n_r
        mass = 1.0 if "unit_mass" in off else self.mass
        inertia = 1.0 if "unit_inertia" in off else self.inertia
        y_rate = -v * xp.sin(phi) if "kinematics_mirrored" in off else v * xp.sin(phi)
        return xp.stack([v * xp.cos(phi), y_rate, omega,
                         (control[:, 0] + sign * n_t) / mass,  # eq 2
                         (control[:, 1] + sign * n_r) / inertia], axis=1)  # eq 3

    def turn_rate(self, state: np.ndarray) -> np.ndarray:
        return state[:, 4]

    def jacobian(self, state):
        """d(x', y') / d(vC, phi): the velocity Jacobian (the SMC acts on vC and phi directly, not via J^T)."""
        phi, v = state[:, 2], state[:, 3]
        c, s = np.cos(phi), np.sin(phi)
        return np.stack([np.stack([c, -v * s], axis=1), np.stack([s, v * c], axis=1)], axis=1)

    def configuration_from_task(self, position):
        raise NotImplementedError("unicycle_dynamic has no inverse kinematics: use the harmonic_smc term")
